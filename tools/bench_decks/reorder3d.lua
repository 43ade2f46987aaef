-- tools/bench --cases reorder: the 3-D Taylor bar of tools/bench_decks/
-- taylor3d.lua (steel, radius 3.2 mm, length 32.4 mm, 200 m/s onto a rigid
-- frictionless wall; Mie-Grueneisen, von Mises, AV + Shaw-Reid), its
-- particles stored in lattice order or shuffled (order=shuffled), reordered
-- along a Morton curve or not (reorder_every=N, 0 = never). dx = 0.218 mm
-- gives about 1e5 particles. Benchmark only: no metrics.
local p = sph.params{
  R = 0.0032, L = 0.0324, dx = 0.000218, v0 = 200.0,
  rho0 = 7850.0, mu = 80e9, yield = 0.6e9, C = 3630.0, S = 1.8, Gamma = 1.81,
  hdx = 1.3, order = "lattice", reorder_every = 0,
  t_end = 8e-5,
}
local sim = sph.simulation{
  dim = 3, name = "reorder3d", hdx = p.hdx, cfl = 0.3, t_end = p.t_end,
  viscosity = { alpha = 1.0, beta = 1.0 },
  correction = { kind = "shaw-reid", lambda = 1.0 },
  reorder_every = p.reorder_every,
}
local steel = sph.material{ name = "steel", rho0 = p.rho0,
  eos = { kind = "mie-grueneisen", C = p.C, S = p.S, Gamma = p.Gamma },
  strength = { kind = "von-mises", mu = p.mu, yield = p.yield } }
sim:body{ name = "bar", material = steel, dx = p.dx, order = p.order,
  shape = sph.cylinder{ base = { 0, 0, 0 }, axis = { 0, 0, 1 }, radius = p.R, length = p.L },
  origin = { 0, 0, 0 }, velocity = { 0, 0, -p.v0 } }  -- sites at (k + 1/2) dx: the first layer half a spacing above the wall
sim:plane{ name = "wall", point = { 0, 0, 0 }, normal = { 0, 0, 1 }, kind = "free-slip" }
sim:run()
