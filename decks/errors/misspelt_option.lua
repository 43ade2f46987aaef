-- Misspelt key inside a nested option table: 'alpah' for 'alpha' (line 6).
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }

local sim = sph.simulation{ dim = 1, t_end = 1e-6 }

local other = sph.simulation{ dim = 1, t_end = 1e-6,
  viscosity = { alpah = 1, beta = 1 },
}
