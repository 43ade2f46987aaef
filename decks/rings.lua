-- P3 (benchmarks.md): colliding rubber rings, 2-D plane strain (Gray,
-- Monaghan & Swift 2001; PySPH's rings.py). Two elastic rings meet at
-- 0.059 c0 each; without a fix for the tensile instability they break up,
-- with artificial stress they bounce and separate.
--
--   sphlua decks/rings.lua                        artificial stress on, dx = 0.5 mm (17,592 particles)
--   sphlua decks/rings.lua artificial_stress=0    watch them fragment
--   sphlua decks/rings.lua dx=0.001 --progress    coarse and quick
--
-- The particle set is PySPH's: lattice points -ro + k dx, kept where
-- ri <= r < ro, shifted by +-spacing. PySPH keeps both rings in one particle
-- array (one continuum); here they are two bodies in compression-only contact
-- (contact=continuum gives PySPH's setting).

local p = sph.params{
  E = 1e7, nu = 0.3975, rho0 = 1.0,
  ri = 0.03, ro = 0.04, spacing = 0.041,
  dx = 0.0005, hdx = 1.5,
  u_f = 0.059,                 -- impact speed of each ring over c0
  kernel = "cubic-spline",
  integrator = "leapfrog",   -- | "predictor-corrector"
  av = true, alpha = 1.0, beta = 1.0,
  correction = "off", lambda = 1.0, form = "paper",
  artificial_stress = 0.3,     -- eps; 0 = off
  xsph = 0.5,                  -- eps; 0 = off
  contact = "compression-only",
  dt = 0.0, cfl = 0.3,
  t_end = 4e-4,                -- separation comes after about 3e-4 s at dx = 1 mm
  snapshots = 25,
}

local mu = p.E / (2 * (1 + p.nu))
local K = p.E / (3 * (1 - 2 * p.nu))
local c0 = math.sqrt(K / p.rho0)   -- PySPH's cs
local u = p.u_f * c0

local sim = sph.simulation{
  dim = 2, name = "rings",
  kernel = p.kernel, integrator = p.integrator, hdx = p.hdx, cfl = p.cfl,
  dt = p.dt > 0 and p.dt or nil,
  t_end = p.t_end,
  viscosity = p.av and { alpha = p.alpha, beta = p.beta } or false,
  correction = p.correction == "off" and "off" or { kind = p.correction, lambda = p.lambda, form = p.form },
  artificial_stress = p.artificial_stress > 0 and { eps = p.artificial_stress, n = 4 } or false,
  xsph = p.xsph > 0 and { eps = p.xsph } or false,
  contact = p.contact,
  output = { every = p.t_end / p.snapshots },
}

local rubber = sph.material{ name = "rubber", rho0 = p.rho0,
  eos = { kind = "linear", K = K },
  strength = { kind = "elastic", mu = mu } }

local function ring(cx)
  return sph.ring{ center = { cx, 0 }, inner = p.ri, outer = p.ro }
end
local half = p.dx / 2
local left = sim:body{ name = "left", material = rubber, dx = p.dx, shape = ring(-p.spacing),
  origin = { -p.spacing - p.ro - half, -p.ro - half }, velocity = { u, 0 } }
local right = sim:body{ name = "right", material = rubber, dx = p.dx, shape = ring(p.spacing),
  origin = { p.spacing - p.ro - half, -p.ro - half }, velocity = { -u, 0 } }

-- every 10 steps: kinetic energy, contact force, fragmentation, approach speed
local ke0, touched, separated_at, worst_detached, worst_cut = nil, false, nil, 0, 0
local E0, worst_drift, worst_dp = nil, 0, 0
local mass_u                                 -- total mass x impact speed, the momentum scale
sim:on_step{ every = 10, function(s)
  local ke = s:kinetic_energy()
  ke0 = ke0 or ke
  E0 = E0 or s:total_energy()
  mass_u = mass_u or s:sum("m") * u
  worst_drift = math.max(worst_drift, math.abs(s:total_energy() / E0 - 1))
  local pm = s:momentum()
  worst_dp = math.max(worst_dp, math.sqrt(pm[1] ^ 2 + pm[2] ^ 2) / mass_u)
  s:record("ke", ke)
  local f = math.abs(s:contact_force(left)[1])
  s:record("contact_force", f)
  if f > 0 then touched = true end
  -- pairs the contact has cut while the rings still push on each other: the
  -- patch's edges letting go before its centre
  if f > 0 then worst_cut = math.max(worst_cut, s:cut_pairs()) end
  s:record("cut_pairs", s:cut_pairs())
  local d = s:detached(left) + s:detached(right)
  s:record("detached", d)
  worst_detached = math.max(worst_detached, d)
  local closing = s:mean("vx", left) - s:mean("vx", right)
  s:record("closing_speed", closing)
  -- apart: the gap between the rings wider than the kernel support (no pair
  -- left between them), and moving apart
  local gap = s:min("x", right) - s:max("x", left)
  if touched and not separated_at and gap > 2 * p.hdx * p.dx and closing < 0 then separated_at = s.time end
end }

sim:run()

local _, ke = sim:series("ke")
sim:report("ke_initial", ke0)
sim:report("ke_final", ke[#ke])
sim:report("ke_recovery", ke[#ke] / ke0)
sim:report("max_detached_particles", worst_detached)
sim:report("max_cut_pairs_in_contact", worst_cut)
sim:report("energy_drift_max", worst_drift)
sim:report("momentum_drift_max", worst_dp)
sim:report("stable", worst_detached == 0 and 1 or 0)
sim:report("separated", separated_at and 1 or 0)
if separated_at then sim:report("separation_time_s", separated_at) end
