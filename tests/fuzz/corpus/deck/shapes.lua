local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 },
  strength = { kind = "elastic", mu = 26e9 } }
local sim = sph.simulation{ dim = 2, max_steps = 2, name = "shapes" }
local u = sph.union{ sph.rectangle{ min = { 0, 0 }, max = { 0.01, 0.01 } }, sph.disc{ center = { 0.01, 0.01 }, radius = 0.004 } }
local d = sph.difference(u, sph.disc{ center = { 0, 0 }, radius = 0.002 })
local p = sph.predicate{ min = { 0, 0 }, max = { 0.01, 0.01 }, inside = function(x, y) return x + y < 0.01 end }
local lo, hi = d:bounds()
sim:body{ name = "a", material = al, dx = 0.001, shape = d }
sim:body{ name = "b", material = al, dx = 0.001, shape = p + sph.rectangle{ min = { 0.02, 0 }, max = { 0.03, 0.01 } } }
sim:run()
