-- A syntax error on line 4 ('=' missing).
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local t = {
  alpha 1,
}
