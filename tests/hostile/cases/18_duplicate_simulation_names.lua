-- expect: 2
-- stderr: 6: sph.simulation: option 'name' 'study' is already the name of the simulation at .*18_duplicate_simulation_names.lua:5
-- Two simulations writing study.h5 over each other.
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local a = sph.simulation{ dim = 1, name = "study", max_steps = 5 }
local b = sph.simulation{ dim = 1, name = "study", max_steps = 5 }
