-- expect: 2
-- stderr: 08_billion_particles.lua:7: sim:body: body 'block': about 1e\+09 particles \(its shape's volume / dx\^3\)
-- stderr: Coarsen dx, or raise the bound with --max-memory MB
-- Refused before a single particle is allocated (it used to take the machine's memory).
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 3, max_steps = 1 }
sim:body{ name = "block", material = al, dx = 1e-4, shape = sph.box{ min = { 0, 0, 0 }, max = { 0.1, 0.1, 0.1 } } }
sim:run()
