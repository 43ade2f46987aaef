-- expect: 2
-- args: --frobnicate
-- stderr: frobnicate
sph.simulation{ dim = 1, max_steps = 1 }
