-- Hostile: asks the engine for a billion particles.
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 3, max_steps = 4 }
sim:body{ name = "cube", material = al, shape = sph.box{ min = { 0, 0, 0 }, max = { 1, 1, 1 } }, dx = 0.001 }
