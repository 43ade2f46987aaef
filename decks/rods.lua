-- P1 (docs/validation.md): collinear impact of two identical elastic rods, 1-D.
-- The paper's first problem. Exact answer from 1-D wave theory: contact
-- lasts 2L/c0, the interface stress is -rho0 c0 v0, and afterwards each rod
-- moves rigidly at the reversed velocity: all kinetic energy comes back.
--
--   sphlua decks/rods.lua                       AV + Shaw-Reid correction
--   sphlua decks/rods.lua correction=off        AV alone
--   sphlua decks/rods.lua av=false              no viscosity
--   sphlua decks/rods.lua n=400 alpha=2 beta=2  finer, stronger AV

local p = sph.params{
  L = 0.1,               -- rod length [m]
  v0 = 10.0,             -- impact speed of each rod [m/s]
  n = 200,               -- particles per rod
  rho0 = 2700.0,         -- [kg/m^3]
  E = 70e9,              -- Young's modulus [Pa]; K = E gives uniaxial stress in 1-D
  av = true,             -- Monaghan artificial viscosity on/off
  alpha = 1.0,
  beta = 1.0,
  correction = "shaw-reid",  -- "shaw-reid" or "off"
  lambda = 1.0,          -- strength of the correction
  form = "paper",        -- "paper", "shepard" or "conservative"
  limiter = "shock",         -- the correction's shock limiter: "shock" | "none" (the paper's: moves shocks)
  limiter_xi = 0.1,
  switch = "none",       -- AV switch: "none", "morris-monaghan" (alpha is then the maximum) or "balsara"
  alpha_min = 0.1,
  integrator = "leapfrog",   -- | "predictor-corrector"
  hdx = 1.3,
  cfl = 0.3,
  t_end_factor = 1.5,    -- end time in units of the contact time 2L/c0 (1.5: 3L/c0)
  snapshots = 20,        -- number of snapshot intervals over the run
}

local c0 = math.sqrt(p.E / p.rho0)
local t_contact = 2 * p.L / c0
local t_end = p.t_end_factor * t_contact
local dx = p.L / p.n
local sigma_exact = p.rho0 * c0 * p.v0

local sim = sph.simulation{
  dim = 1,
  name = "rods",
  integrator = p.integrator,
  hdx = p.hdx,
  cfl = p.cfl,
  t_end = t_end,
  viscosity = p.av and { alpha = p.alpha, beta = p.beta, switch = p.switch, alpha_min = p.alpha_min } or false,
  correction = p.correction == "off" and "off" or { kind = p.correction, lambda = p.lambda, form = p.form,
                                                    limiter = p.limiter, shock_xi = p.limiter_xi },
  contact = "compression-only",
  output = { every = t_end / p.snapshots },
}

local aluminium = sph.material{
  name = "aluminium",
  rho0 = p.rho0,
  eos = { kind = "linear", K = p.E },
}

local left = sim:body{ name = "left", material = aluminium, dx = dx,
                       shape = sph.segment{ from = -p.L, to = 0 }, velocity = { p.v0 } }
local right = sim:body{ name = "right", material = aluminium, dx = dx,
                        shape = sph.segment{ from = 0, to = p.L }, velocity = { -p.v0 } }

-- Diagnostics, every step: kinetic energy, the contact force, the stress at
-- the interface (mean over the 4 particles on each side of it).
local peak_force, last_contact, peak_stress = 0, 0, 0
local k = 4
sim:on_step{ every = 1, function(s)
  s:record("ke", s:kinetic_energy())
  s:record("total_energy", s:total_energy())
  local f = math.abs(s:contact_force(left)[1])
  s:record("contact_force", f)
  if f > peak_force then peak_force = f end
  if f > 1e-3 * peak_force then last_contact = s.time end
  local sl = s:mean("sigma_xx", { body = left, first = p.n - k + 1, count = k })
  local sr = s:mean("sigma_xx", { body = right, first = 1, count = k })
  local si = 0.5 * (sl + sr)
  s:record("interface_stress", si)
  if si < peak_stress then peak_stress = si end
end }

sim:run()

local t, ke = sim:series("ke")
local _, etot = sim:series("total_energy")
local max_drift = 0
for i = 1, #etot do max_drift = math.max(max_drift, math.abs(etot[i] / etot[1] - 1)) end
local final = sim:state()
local mass = p.rho0 * p.L
local v_left = final:momentum(left)[1] / mass
local v_right = final:momentum(right)[1] / mass

sim:report("ke_recovery", ke[#ke] / ke[1])
sim:report("contact_time_err", last_contact / t_contact - 1)
sim:report("rebound_velocity_err", math.max(math.abs(v_left / -p.v0 - 1), math.abs(v_right / p.v0 - 1)))
sim:report("peak_stress_err", math.abs(peak_stress) / sigma_exact - 1)
sim:report("contact_time_us", last_contact * 1e6)
sim:report("contact_time_exact_us", t_contact * 1e6)
sim:report("rebound_velocity_left", v_left)
sim:report("rebound_velocity_right", v_right)
sim:report("peak_interface_stress_MPa", peak_stress / 1e6)
sim:report("energy_drift_max", max_drift)

-- The picture of the run: the stress waves in the rods at four times.
print("picture: tools/plot snapshot " .. sph.out_dir .. " --field sigma_xx --frames 4  ->  "
      .. sph.out_dir .. "/rods_sigma_xx.png")
