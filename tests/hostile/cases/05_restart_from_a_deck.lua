-- expect: 2
-- args: --restart {case}
-- stderr: not a sphlua checkpoint
-- The deck file itself given as the checkpoint.
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, max_steps = 5 }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.001 }
sim:run()
