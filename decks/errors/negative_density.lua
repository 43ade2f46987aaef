-- An impossible value: rho0 must be > 0 (line 3).
local ok = sph.material{ name = "ok", rho0 = 1000, eos = { kind = "linear", K = 2e9 } }
local bad = sph.material{ name = "bad", rho0 = -1, eos = { kind = "linear", K = 2e9 } }
