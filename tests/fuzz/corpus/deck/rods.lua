local p = sph.params{ n = 20, v0 = 10.0, av = true, correction = "shaw-reid" }
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, hdx = 1.3, cfl = 0.3, t_end = 1e-5,
  viscosity = p.av and { alpha = 1, beta = 1 } or false,
  correction = { kind = p.correction, lambda = 1, form = "paper" }, contact = "compression-only",
  output = { every = 1e-6 } }
sim:body{ name = "l", material = al, dx = 0.1 / p.n, shape = sph.segment{ from = -0.1, to = 0 }, velocity = { p.v0 } }
sim:body{ name = "r", material = al, dx = 0.1 / p.n, shape = sph.segment{ from = 0, to = 0.1 }, velocity = { -p.v0 } }
sim:on_step{ every = 1, function(s) s:record("ke", s:kinetic_energy()) end }
sim:run()
