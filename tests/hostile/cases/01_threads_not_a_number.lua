-- expect: 2
-- args: --threads abc --dry-run
-- stderr: --threads: must be a positive integer, got 'abc'
-- A command line: the deck itself is fine.
sph.simulation{ dim = 1, max_steps = 1 }
