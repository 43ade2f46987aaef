-- P6 (docs/validation.md): the Parkes cantilever, the paper's third problem.
-- A 2-D plane-strain steel cantilever (L = 0.2 m, depth H = 0.01 m,
-- perfectly plastic, Y = 250 MPa), clamped over 0.02 m at its root by fixed
-- particles, is struck at its tip by a mass G that moves with the tip.
-- Rigid-perfectly-plastic theory (Parkes 1955; Jones, Structural Impact,
-- ch. 3) gives the permanent tip deflection
--   W_f = (2 gamma^2 m L^2 V0^2 / (3 M0)) [ln(1 + 1/(2 gamma)) + 1/(2 (1 + 2 gamma))],
-- 16.6 mm for gamma = G/(m L) = 1 and V0 = 10 m/s. The input energy is only
-- ~8x the elastic capacity (~2x at V0 = 5), so elasticity matters: an
-- elastic-plastic beam model of this same problem (tools/parkes_reference.py)
-- gives 3.3 / 18.4 / 43.1 mm at V0 = 5 / 10 / 15, not a V0^2 trend.
--
--   sphlua decks/parkes.lua                         AV + correction, dx = 1 mm
--   sphlua decks/parkes.lua V0=5                    the V0^2 trend: 5, 10, 15 m/s
--   sphlua decks/parkes.lua correction=off dx=0.002
--   sphlua decks/parkes.lua yield=1e15 V0=1        elastic: the beam's stiffness
--                                                  (rebound_half_period_ms)
--
-- The striker is modelled as a block of particles bonded to the tip
-- (a square H x H beyond x = L, density G / H^2, steel's elastic moduli so
-- it stays elastic), moving at V0 while the beam is at rest. Its density is
-- 20x the beam's: the continuity equation is in the volume form, which the
-- mass form gets wrong at such an interface (docs/formulation.md 3). The run
-- ends once the tip has swung back from its maximum deflection to its
-- first elastic minimum; the permanent deflection is the mean of the two
-- (the elastic vibration about the permanent shape).

local p = sph.params{
  L = 0.2, H = 0.01, clamp = 0.02, dx = 0.001,
  V0 = 10.0, gamma = 1.0,
  rho0 = 7850.0, E = 200e9, nu = 0.3, yield = 250e6,
  hdx = 1.3, kernel = "cubic-spline",
  integrator = "leapfrog",   -- | "predictor-corrector"
  av = true, alpha = 1.0, beta = 1.0,
  correction = "shaw-reid", lambda = 1.0, form = "paper",
  limiter = "shock", limiter_xi = 0.1,  -- the correction's shock limiter: "shock" | "none" (moves shocks)
  switch = "none",           -- | "morris-monaghan" | "balsara" (AV off in shear and rotation)
  continuity = "volume",
  gradient_correction = false,  -- Randles-Libersky correction of the velocity gradient
  cfl = 0.3,
  t_end = 0.03,           -- cap; the deck stops itself at the elastic rebound
  stop_at_rebound = true, -- false: run to t_end (the vibration about the permanent shape)
  snapshots = 30,
}

local mu = p.E / (2 * (1 + p.nu))
local K = p.E / (3 * (1 - 2 * p.nu))
local m = p.rho0 * p.H                     -- beam mass per unit length and depth
local G = p.gamma * m * p.L                -- striker mass per unit depth
local M0 = 2 / math.sqrt(3) * p.yield * p.H ^ 2 / 4
local g = p.gamma
local W_rp = 2 * g ^ 2 * m * p.L ^ 2 * p.V0 ^ 2 / (3 * M0)
           * (math.log(1 + 1 / (2 * g)) + 1 / (2 * (1 + 2 * g)))

local sim = sph.simulation{
  dim = 2, name = "parkes",
  kernel = p.kernel, integrator = p.integrator, hdx = p.hdx, cfl = p.cfl,
  t_end = p.t_end,
  viscosity = p.av and { alpha = p.alpha, beta = p.beta, switch = p.switch } or false,
  correction = p.correction == "off" and "off" or { kind = p.correction, lambda = p.lambda, form = p.form,
                                                    limiter = p.limiter, shock_xi = p.limiter_xi },
  contact = "continuum",     -- clamp, beam and striker are bonded
  continuity = p.continuity,
  gradient_correction = p.gradient_correction,
  output = { every = p.t_end / p.snapshots },
}

local steel = sph.material{ name = "steel", rho0 = p.rho0, eos = { kind = "linear", K = K },
  strength = { kind = "von-mises", mu = mu, yield = p.yield } }
local rho_striker = G / p.H ^ 2
local striker_mat = sph.material{ name = "striker", rho0 = rho_striker, eos = { kind = "linear", K = K },
  strength = { kind = "elastic", mu = mu } }

local dx, H = p.dx, p.H
local origin = { -p.clamp, -H / 2 }       -- one lattice for all three bodies
sim:body{ name = "clamp", material = steel, dx = dx, fixed = true, origin = origin,
  shape = sph.rectangle{ min = { -p.clamp, -H / 2 }, max = { 0, H / 2 } }, velocity = { 0, 0 } }
local beam = sim:body{ name = "beam", material = steel, dx = dx, origin = origin,
  shape = sph.rectangle{ min = { 0, -H / 2 }, max = { p.L, H / 2 } }, velocity = { 0, 0 } }
local striker = sim:body{ name = "striker", material = striker_mat, dx = dx, origin = origin,
  shape = sph.rectangle{ min = { p.L, -H / 2 }, max = { p.L + H, H / 2 } }, velocity = { 0, -p.V0 } }

-- tip deflection = mean displacement of the striker (it moves with the tip);
-- the swing reverses when the striker's mean velocity changes sign
local y0
local phase, w_max, w_min, t_max, t_min = "loading", nil, nil, nil, nil
sim:on_step{ every = 10, function(s)
  local y = s:mean("y", striker)
  y0 = y0 or y
  local w = y0 - y                          -- downward deflection, positive
  local vy = s:momentum(striker)[2] / s:sum("m", striker)
  s:record("tip_deflection_mm", w * 1e3)
  s:record("striker_velocity", vy)
  s:record("striker_ke_fraction", s:kinetic_energy(striker) / (0.5 * G * p.V0 ^ 2))
  if phase == "loading" and vy >= 0 then
    phase, w_max, t_max = "rebound", w, s.time
  elseif phase == "rebound" and vy <= 0 then
    phase, w_min, t_min = "vibrating", w, s.time
    if p.stop_at_rebound then s:stop("elastic rebound complete") end
  end
end }

sim:run()

local final = sim:state()
local w_perm = w_min and 0.5 * (w_max + w_min) or nil
sim:report("rigid_plastic_mm", W_rp * 1e3)
if w_max then sim:report("max_deflection_mm", w_max * 1e3); sim:report("t_max_ms", t_max * 1e3) end
if w_perm then
  sim:report("tip_deflection_mm", w_perm * 1e3)
  sim:report("tip_deflection_ratio", w_perm / W_rp)
  sim:report("elastic_amplitude_mm", 0.5 * (w_max - w_min) * 1e3)
  -- from maximum to rebound minimum: half a period of the swing (with
  -- yield=1e15 V0=1 the elastic beam's, to compare with tools/parkes_reference.py)
  sim:report("rebound_half_period_ms", (t_min - t_max) * 1e3)
end
-- where the beam yielded most: the root hinge (x near 0) or a travelling hinge
local xs, ep = final:values("x", beam), final:values("eps_p", beam)
local imax = 1
for i = 2, #ep do if ep[i] > ep[imax] then imax = i end end
sim:report("max_eps_p", ep[imax])
sim:report("hinge_x_mm", xs[imax] * 1e3)
