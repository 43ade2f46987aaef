local water = sph.material{ name = "w", rho0 = 1000, eos = { kind = "tait", c0 = 1480, gamma = 7 } }
local gas = sph.material{ name = "g", rho0 = 1.2, eos = { kind = "ideal-gas", gamma = 1.4 } }
local sim = sph.simulation{ dim = 2, max_steps = 5,
  viscosity = { alpha = 1.5, switch = "morris-monaghan", alpha_min = 0.1, decay = 0.2 } }
sim:body{ name = "w", material = water, dx = 0.002, shape = sph.rectangle{ min = { 0, 0 }, max = { 0.02, 0.01 } } }
sim:body{ name = "g", material = gas, dx = 0.002, shape = sph.ring{ center = { 0.05, 0 }, inner = 0.005, outer = 0.01 },
  fixed = true, origin = { 0, 0 } }
sim:run()
