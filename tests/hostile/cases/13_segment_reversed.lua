-- expect: 2
-- stderr: 4: sph.segment: option 'to' must exceed 'from'
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local s = sph.segment{ from = 1, to = -1 }
