-- sphlua: sandbox
-- The first line asks for the sandbox before any code runs: this deck is
-- sandboxed even without --sandbox on the command line.
assert(sph.sandboxed)
os.execute("true")
