-- Hostile: a shape predicate that never returns.
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 2, max_steps = 4 }
local blob = sph.predicate{ min = { 0, 0 }, max = { 0.01, 0.01 }, inside = function(x, y) while true do end end }
sim:body{ name = "blob", material = al, shape = blob, dx = 0.001 }
