-- The effects ladder of tools/bench: one 2-D scene (a steel block hitting a
-- rigid wall at 200 m/s, plane strain, mirror wall) with the effects switched
-- on one by one: hydro only; + strength (elastic); + plasticity (von Mises);
-- + AV; + correction; + artificial stress; + XSPH. Benchmark only.
local p = sph.params{
  dx = 0.0002, W = 0.0076, L = 0.0254,
  strength = "none",           -- none | elastic | plastic
  av = false, correction = false, artificial_stress = 0.0, xsph = 0.0,
  t_end = 8e-5,
  skin = 0.2,                  -- the Verlet skin (neighbour_skin)
}
local sim = sph.simulation{
  dim = 2, name = "effects", hdx = 1.3, cfl = 0.3, t_end = p.t_end, neighbour_skin = p.skin,
  viscosity = p.av and { alpha = 1.0, beta = 1.0 } or false,
  correction = p.correction and { kind = "shaw-reid", lambda = 1.0 } or "off",
  artificial_stress = p.artificial_stress > 0 and { eps = p.artificial_stress, n = 4 } or false,
  xsph = p.xsph > 0 and { eps = p.xsph } or false,
}
local strength = ({
  none = nil,
  elastic = { kind = "elastic", mu = 80e9 },
  plastic = { kind = "von-mises", mu = 80e9, yield = 0.6e9 },
})[p.strength]
local steel = sph.material{ name = "steel", rho0 = 7850.0,
  eos = { kind = "mie-grueneisen", C = 3630.0, S = 1.8, Gamma = 1.81 }, strength = strength }
sim:body{ name = "block", material = steel, dx = p.dx,
  shape = sph.rectangle{ min = { -p.W / 2, 0 }, max = { p.W / 2, p.L } },
  velocity = { 0, -200.0 } }  -- the default origin: the first row half a spacing above the wall
sim:plane{ name = "wall", point = { 0, 0 }, normal = { 0, 1 }, kind = "free-slip" }
sim:run()
