-- expect: 2
-- args: --steps -5
-- stderr: --steps: must be a positive integer, got '-5'
sph.simulation{ dim = 1, max_steps = 1 }
