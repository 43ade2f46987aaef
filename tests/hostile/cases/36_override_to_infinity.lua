-- expect: 2
-- args: v0=1e999
-- stderr: 7: sim:body: element 1 of option 'velocity' must be a finite number, got inf
local p = sph.params{ v0 = 10 }
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, max_steps = 3 }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.001, velocity = { p.v0 } }
sim:run()
