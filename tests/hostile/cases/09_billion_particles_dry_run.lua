-- expect: 2
-- args: --dry-run
-- stderr: body 'block': about 1e\+09 particles
-- A dry run is refused as the run would be, and allocates nothing meanwhile.
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 3, max_steps = 1 }
sim:body{ name = "block", material = al, dx = 1e-4, shape = sph.box{ min = { 0, 0, 0 }, max = { 0.1, 0.1, 0.1 } } }
sim:run()
