local cu = sph.material{ name = "cu", rho0 = 8930,
  eos = { kind = "mie-grueneisen", C = 3940, S = 1.49, Gamma = 2.0, tension = "cubic" },
  strength = { kind = "von-mises", mu = 46e9, yield = 90e6, hardening = 1e8 } }
local sim = sph.simulation{ dim = 2, kernel = "wendland-c2", max_steps = 10, gravity = { 0, -9.81 },
  artificial_stress = { eps = 0.3, n = 4 }, xsph = { eps = 0.5 }, continuity = "volume" }
sim:body{ name = "disc", material = cu, dx = 0.001, shape = sph.disc{ center = { 0, 0 }, radius = 0.005 } }
sim:plane{ name = "floor", point = { 0, -0.006 }, normal = { 0, 1 }, kind = "no-slip" }
sim:run()
