-- expect: 2
-- args: n=1e12
-- stderr: body .bar.: about 1e\+12 particles
-- An integer parameter overridden to a trillion particles.
local p = sph.params{ n = 40 }
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, max_steps = 3 }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.01 / p.n }
sim:run()
