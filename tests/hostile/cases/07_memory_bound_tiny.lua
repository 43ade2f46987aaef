-- expect: 2
-- args: --max-memory 0.01
-- stderr: 07_memory_bound_tiny.lua:8: sim:body: body 'bar': about 1e\+04 particles
-- stderr: above the memory bound of 10 kB \(--max-memory 0.01\)
-- A small deck, a bound smaller still.
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, max_steps = 5 }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 10 }, dx = 0.001 }
sim:run()
