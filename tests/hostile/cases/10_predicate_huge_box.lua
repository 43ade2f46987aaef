-- expect: 2
-- stderr: body 'blob': about 8e\+09 particles \(its predicate's box / dx\^3
-- A predicate over 8e9 lattice sites: refused before its first call (it used to hang).
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 3, max_steps = 1 }
sim:body{ name = "blob", material = al, dx = 1e-4,
          shape = sph.predicate{ min = { 0, 0, 0 }, max = { 0.2, 0.2, 0.2 },
                                 inside = function(x, y, z) return x * x + y * y + z * z < 0.01 end } }
sim:run()
