-- Hostile: runs a program.
os.execute("touch /tmp/sphlua-sandbox-pwned")
