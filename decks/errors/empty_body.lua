-- A shape smaller than dx holds no particle (line 5).
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, max_steps = 10 }
local speck = sph.segment{ from = 0, to = 1e-6 }
sim:body{ name = "speck", material = al, shape = speck, dx = 0.001 }
