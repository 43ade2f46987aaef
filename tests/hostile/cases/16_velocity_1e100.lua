-- expect: 3
-- stderr: projected cost at step 0
-- stderr: the speed \|v\| = 1e\+100 m/s of particle 0 of body 'bar'
-- stderr: check the velocity of body 'bar'
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, t_end = 1e-5 }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.01 / 40, velocity = { 1e100 } }
sim:run()
