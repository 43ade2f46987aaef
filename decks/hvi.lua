-- P7 (docs/validation.md): high-velocity impact, the hard case. PySPH's
-- impact.py geometry: a steel disc (r = 5 mm) at 3.1 km/s onto an aluminium
-- plate 2 mm thick and 40 mm tall; Mie-Grueneisen and von Mises for both
-- (Howell & Ball 2002, in SI: see tools/pysph/README.md for the three
-- places where the shipped script differs), Monaghan AV alpha = 1,
-- beta = 1.5, XSPH 0.5, artificial stress 0.3. The disc perforates the plate.
--
--   sphlua decks/hvi.lua                        dx = 0.1 mm (PySPH's), 8 us
--   sphlua decks/hvi.lua v0=6000                the 6 km/s variant
--   sphlua decks/hvi.lua dx=0.0004              coarse (CI)
--
-- The run checks the stability criteria of P7 as it goes (no NaN: the
-- engine stops with exit 3; no particle faster than 2 v0; total energy
-- drift; dt above 1e-3 of the first) and reports them; `strict=true`
-- stops the run at the first violation.

local p = sph.params{
  r = 0.005, dx = 0.0001, thickness = 0.002, height = 0.04,
  v0 = 3100.0,
  -- aluminium plate, steel projectile (Howell & Ball 2002, Table 1)
  rho_al = 2785.0, C_al = 5328.0, S_al = 1.338, Gamma_al = 2.0, mu_al = 27.6e9, Y_al = 0.3e9,
  rho_st = 7900.0, C_st = 4600.0, S_st = 1.490, Gamma_st = 2.17, mu_st = 85.3e9, Y_st = 0.979e9,
  hdx = 1.3, kernel = "cubic-spline",
  integrator = "leapfrog",   -- | "predictor-corrector"
  av = true, alpha = 1.0, beta = 1.5, eta = 0.1,
  correction = "off", lambda = 1.0, form = "paper",
  limiter = "shock", limiter_xi = 0.1,  -- the correction's shock limiter: "shock" | "none" (moves shocks)
  switch = "none",
  artificial_stress = 0.3,   -- eps; 0 = off
  xsph = 0.5,                -- eps; 0 = off
  cfl = 0.3,
  t_end = 8e-6,
  strict = false,
  snapshots = 16,
}

local sim = sph.simulation{
  dim = 2, name = "hvi",
  kernel = p.kernel, integrator = p.integrator, hdx = p.hdx, cfl = p.cfl,
  t_end = p.t_end,
  viscosity = p.av and { alpha = p.alpha, beta = p.beta, eta = p.eta, switch = p.switch } or false,
  correction = p.correction == "off" and "off" or { kind = p.correction, lambda = p.lambda, form = p.form,
                                                    limiter = p.limiter, shock_xi = p.limiter_xi },
  artificial_stress = p.artificial_stress > 0 and { eps = p.artificial_stress } or false,
  xsph = p.xsph > 0 and { eps = p.xsph } or false,
  output = { every = p.t_end / p.snapshots },
}

local al = sph.material{ name = "aluminium", rho0 = p.rho_al,
  eos = { kind = "mie-grueneisen", C = p.C_al, S = p.S_al, Gamma = p.Gamma_al },
  strength = { kind = "von-mises", mu = p.mu_al, yield = p.Y_al } }
local steel = sph.material{ name = "steel", rho0 = p.rho_st,
  eos = { kind = "mie-grueneisen", C = p.C_st, S = p.S_st, Gamma = p.Gamma_st },
  strength = { kind = "von-mises", mu = p.mu_st, yield = p.Y_st } }

local dx, r = p.dx, p.r
-- PySPH's lattices: the plate at x = k dx (0 <= x <= thickness), y = -h/2 + k dx;
-- the disc at -r + k dx inside the circle, shifted by -(r + 2 dx)
local plate = sim:body{ name = "plate", material = al, dx = dx,
  origin = { -dx / 2, -p.height / 2 - dx / 2 },
  shape = sph.rectangle{ min = { -dx / 2, -p.height / 2 - dx / 2 },
                         max = { p.thickness + dx / 2, p.height / 2 + dx / 2 } } }
local xc = -(r + 2 * dx)
local disc = sim:body{ name = "projectile", material = steel, dx = dx,
  origin = { xc - r - dx / 2, -r - dx / 2 },
  shape = sph.disc{ center = { xc, 0 }, radius = r },
  velocity = { p.v0, 0 } }

local E0, dt0
local worst = { speed = 0, drift = 0, dt = 1, fast = 0, fast_mass = 0 }
local M = nil
local violation
sim:on_step{ every = 5, function(s)
  local E = s:total_energy()
  E0 = E0 or E
  dt0 = dt0 or s.dt
  local drift = math.abs(E / E0 - 1)
  local speed = s:max("speed") / p.v0
  local dtr = s.dt / dt0
  worst.speed = math.max(worst.speed, speed)
  worst.drift = math.max(worst.drift, drift)
  worst.dt = math.min(worst.dt, dtr)
  s:record("energy_drift", E / E0 - 1)
  s:record("max_speed_ratio", speed)
  s:record("dt_ratio", dtr)
  s:record("projectile_velocity", s:momentum(disc)[1] / (s:sum("m", disc)))
  if speed > 2 then
    -- how much is that fast: a jet of a few particles or a spray of material
    M = M or s:sum("m")
    local v, m, n, mf = s:values("speed"), s:values("m"), 0, 0
    for i = 1, #v do if v[i] > 2 * p.v0 then n, mf = n + 1, mf + m[i] end end
    if n > worst.fast then worst.fast, worst.t_fast = n, s.time end
    worst.fast_mass = math.max(worst.fast_mass, mf / M)
  end
  if not violation then
    if speed > 2 then violation = "a particle faster than 2 v0"
    elseif dtr < 1e-3 then violation = "dt below 1e-3 of the first" end
    if violation and p.strict then s:stop(violation) end
  end
end }

sim:run()

local final = sim:state()
local vres = final:momentum(disc)[1] / final:sum("m", disc)
sim:report("max_speed_ratio", worst.speed)
sim:report("energy_drift_max", worst.drift)
sim:report("dt_ratio_min", worst.dt)
sim:report("fast_particles_max", worst.fast)      -- most particles above 2 v0 at once
sim:report("fast_mass_fraction_max", worst.fast_mass)
if worst.t_fast then sim:report("fast_particles_time_us", worst.t_fast * 1e6) end
sim:report("stable", (violation == nil and worst.drift < 0.05) and 1 or 0)
sim:report("residual_velocity_ratio", vres / p.v0)
-- the projectile's deepest point past the plate's front face (x = 0)
sim:report("penetration_mm", final:max("x", disc) * 1e3)
sim:report("perforated", final:max("x", disc) > p.thickness and 1 or 0)
sim:report("plate_detached", final:detached(plate))
