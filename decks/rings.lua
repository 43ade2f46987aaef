-- P3 (docs/validation.md): colliding rubber rings, 2-D plane strain (Gray,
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
  limiter = "shock", limiter_xi = 0.1,  -- the correction's shock limiter: "shock" | "none" (moves shocks)
  artificial_stress = 0.3,     -- eps; 0 = off
  xsph = 0.5,                  -- eps; 0 = off
  contact = "compression-only",
  spin = 0.0,                  -- the left ring's rim speed about its centre, over the impact speed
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
  correction = p.correction == "off" and "off" or { kind = p.correction, lambda = p.lambda, form = p.form,
                                                    limiter = p.limiter, shock_xi = p.limiter_xi },
  artificial_stress = p.artificial_stress > 0 and { eps = p.artificial_stress, n = 4 } or false,
  xsph = p.xsph > 0 and { eps = p.xsph } or false,
  contact = p.contact,
  output = { every = p.t_end / p.snapshots },
}

local rubber = sph.material{ name = "rubber", rho0 = p.rho0,
  eos = { kind = "linear", K = K },
  strength = { kind = "elastic", mu = mu } }

-- PySPH keeps the lattice points with ri <= r < ro. Where ri and ro are
-- multiples of dx, points lie exactly on both circles, and the lattice fill
-- decides such a point at a copy nudged towards +x and +y (lattice.cpp): it
-- kept the point at r = ro on each ring's -x and -y sides and dropped the
-- one at r = ri there, so each ring had a lone particle standing out of its
-- -x side (the left ring's back, the right ring's front) and none on its +x
-- side. Both circles are therefore drawn a hair (1e-6 dx, far below the
-- distance of any other lattice point from them, which is at least about
-- dx^2 / (2 ro)) inside: every point on ri is kept, every point on ro dropped,
-- and each ring is the mirror image of the other.
local hair = 1e-6 * p.dx
local function ring(cx)
  return sph.ring{ center = { cx, 0 }, inner = p.ri - hair, outer = p.ro - hair }
end
local half = p.dx / 2
-- spin: a glancing blow without the mirror symmetry of the head-on one (in
-- which the two rings' errors of a non-conservative scheme cancel exactly)
local w = p.spin * u / p.ro
local left = sim:body{ name = "left", material = rubber, dx = p.dx, shape = ring(-p.spacing),
  origin = { -p.spacing - p.ro - half, -p.ro - half },
  velocity = function(x, y) return u - w * y, w * (x + p.spacing) end }
local right = sim:body{ name = "right", material = rubber, dx = p.dx, shape = ring(p.spacing),
  origin = { p.spacing - p.ro - half, -p.ro - half }, velocity = { -u, 0 } }

-- The set-up is mirror-symmetric about x = 0: particles of one ring with no
-- particle of the other at their mirror image (to 1e-3 dx), both rings
-- counted. Measured once, at the first callback (the motion keeps it).
local function mirror_unmatched(s)
  local q = 1e-3 * p.dx
  local function key(x, y) return string.format("%d:%d", math.floor(x / q + 0.5), math.floor(y / q + 0.5)) end
  local seen, n = {}, 0
  local xl, yl = s:values("x", left), s:values("y", left)
  for i = 1, #xl do seen[key(-xl[i], yl[i])] = true end
  local xr, yr = s:values("x", right), s:values("y", right)
  for i = 1, #xr do if seen[key(xr[i], yr[i])] then n = n + 1 end end
  return #xl + #xr - 2 * n
end

-- A crack through a ring's wall: the widest empty wedge about the ring's
-- centroid (no particle at any radius), as an arc at the ring's mid radius,
-- in lattice spacings. An intact ring has particles at every angle (about
-- 0.1 dx apart at dx = 0.5 mm); a crack that opens into a C shows as the
-- width of its opening. The detached count cannot see it: the two lips of
-- the C are still one cluster.
local function hoop_gap(s, body)
  local x, y = s:values("x", body), s:values("y", body)
  local cx, cy = s:mean("x", body), s:mean("y", body)
  local th = {}
  for i = 1, #x do th[i] = math.atan(y[i] - cy, x[i] - cx) end
  table.sort(th)
  local gap = th[1] + 2 * math.pi - th[#th]
  for i = 2, #th do gap = math.max(gap, th[i] - th[i - 1]) end
  return gap * 0.5 * (p.ri + p.ro) / p.dx
end

-- every 10 steps: kinetic energy, contact force, fragmentation, approach speed
-- (every 100 the hoop gap)
local asymmetry, worst_gap = nil, { 0, 0 }
local ke0, touched, separated_at, worst_detached, worst_cut = nil, false, nil, 0, 0
local E0, worst_drift, worst_dp, ke_separated = nil, 0, 0, nil
local mass_u                                 -- total mass x impact speed, the momentum scale
sim:on_step{ every = 10, function(s)
  local ke = s:kinetic_energy()
  asymmetry = asymmetry or mirror_unmatched(s)
  if s.step % 100 == 0 then
    for k, b in ipairs{ left, right } do
      local g = hoop_gap(s, b)
      s:record(k == 1 and "hoop_gap_left" or "hoop_gap_right", g)
      worst_gap[k] = math.max(worst_gap[k], g)
    end
  end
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
  if touched and not separated_at and gap > 2 * p.hdx * p.dx and closing < 0 then
    separated_at, ke_separated = s.time, ke
  end
end }

sim:run()

local _, ke = sim:series("ke")
sim:report("ke_initial", ke0)
sim:report("ke_final", ke[#ke])
sim:report("ke_recovery", ke[#ke] / ke0)
sim:report("max_detached_particles", worst_detached)
sim:report("mirror_unmatched_particles", asymmetry)
sim:report("max_hoop_gap_left_dx", worst_gap[1])
sim:report("max_hoop_gap_right_dx", worst_gap[2])
sim:report("max_cut_pairs_in_contact", worst_cut)
sim:report("energy_drift_max", worst_drift)
sim:report("momentum_drift_max", worst_dp)
sim:report("stable", worst_detached == 0 and 1 or 0)
sim:report("separated", separated_at and 1 or 0)
if separated_at then
  sim:report("separation_time_s", separated_at)
  -- PySPH's ke_recovery (tools/pysph): KE at separation; ke_recovery above is
  -- at t_end, where the rings' vibration moves it by about +-10 %
  sim:report("ke_at_separation", ke_separated / ke0)
end
