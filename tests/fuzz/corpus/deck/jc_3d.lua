local steel = sph.material{ name = "s", rho0 = 7850, eos = { kind = "linear", K = 160e9 },
  strength = { kind = "johnson-cook", mu = 80e9, A = 350e6, B = 275e6, n = 0.36, C = 0.022,
               epsdot0 = 1, cv = 477, T_room = 293, T_melt = 1793, m = 1 } }
local sim = sph.simulation{ dim = 3, dt = 1e-8, max_steps = 3 }
local s = sph.cylinder{ base = { 0, 0, 0 }, axis = { 0, 0, 1 }, radius = 0.002, length = 0.004 }
  - sph.sphere{ center = { 0, 0, 0 }, radius = 0.001 }
sim:body{ name = "c", material = steel, dx = 0.0005, shape = s, velocity = function(x, y, z) return 0, 0, -100 end }
sim:run()
