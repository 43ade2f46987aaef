-- P2 (docs/validation.md): oscillating cantilever plate, 2-D plane strain
-- (Gray, Monaghan & Swift 2001; PySPH's oscillating_plate.py). A plate
-- clamped over L/4 at its root by three layers of fixed particles is given
-- the first bending mode as initial velocity and left to swing. Thin-plate
-- theory: omega^2 = E H^2 k^4 / (12 rho0 (1 - nu^2)), period 0.2541 s.
--
--   sphlua decks/plate.lua                      AV + correction, dx = 2 mm
--   sphlua decks/plate.lua correction=off dx=0.001
--   sphlua decks/plate.lua periods=1 --progress
--   sphlua decks/plate.lua gradient_correction=true clamp=fixed    the accurate recipe
--       (period -0.7 % at dx = 2 mm, +2.4 % at 1 mm; PySPH's input: +8.7 / +10 %)
--
-- The particle set reproduces PySPH's: lattice points at -L/4 + k dx along
-- the plate and -H/2 + k dx across it (both ends included, so the plate is
-- H + dx thick in particles), walls above, below and behind the root.

local p = sph.params{
  L = 0.2, H = 0.02, dx = 0.002,
  rho0 = 1000.0, E = 2e6, nu = 0.3975,
  Vf = 0.05,             -- tip velocity over the sound speed
  kL = 1.875,            -- first mode
  hdx = 1.3,
  kernel = "cubic-spline",
  integrator = "leapfrog",   -- | "predictor-corrector"
  av = true, alpha = 1.0, beta = 1.0,
  correction = "shaw-reid", lambda = 1.0, form = "paper",
  limiter = "shock", limiter_xi = 0.1,  -- the correction's shock limiter: "shock" | "none" (moves shocks)
  artificial_stress = 0.3,   -- eps; 0 = off
  xsph = 0.5,                -- eps; 0 = off
  gradient_correction = false,  -- Randles-Libersky correction of the velocity gradient
  dt = 0.0,              -- 0: CFL; PySPH's input uses 1e-5
  cfl = 0.3,
  clamp = "sandwich",    -- PySPH's: the root L/4 lies free between fixed layers; "fixed": the root is fixed too
  thickness = "pysph",   -- PySPH's H/dx + 1 layers (the plate is H + dx thick); "exact": H/dx layers
  periods = 3.6,         -- run length in theoretical periods (3 swings and more at +12 %)
  snapshots = 40,
}

local mu = p.E / (2 * (1 + p.nu))
local K = p.E / (3 * (1 - 2 * p.nu))
local c0 = math.sqrt(K / p.rho0)          -- as PySPH: the bulk sound speed
local k = p.kL / p.L
local omega = math.sqrt(p.E * p.H^2 * k^4 / (12 * p.rho0 * (1 - p.nu^2)))
local T = 2 * math.pi / omega
local dx = p.dx
local root = p.L / 4
local layers = 3

local sim = sph.simulation{
  dim = 2, name = "plate",
  kernel = p.kernel, integrator = p.integrator, hdx = p.hdx, cfl = p.cfl,
  dt = p.dt > 0 and p.dt or nil,
  t_end = p.periods * T,
  viscosity = p.av and { alpha = p.alpha, beta = p.beta } or false,
  correction = p.correction == "off" and "off" or { kind = p.correction, lambda = p.lambda, form = p.form,
                                                    limiter = p.limiter, shock_xi = p.limiter_xi },
  artificial_stress = p.artificial_stress > 0 and { eps = p.artificial_stress } or false,
  xsph = p.xsph > 0 and { eps = p.xsph } or false,
  gradient_correction = p.gradient_correction,
  contact = "continuum",      -- the plate is bonded to its clamp
  output = { every = p.periods * T / p.snapshots },
}

local rubber = sph.material{ name = "plate", rho0 = p.rho0,
  eos = { kind = "linear", K = K },
  strength = { kind = "elastic", mu = mu } }

-- cell-centred lattice boxes whose centres fall on PySPH's points
local function box(x0, x1, y0, y1)
  return sph.rectangle{ min = { x0 - dx / 2, y0 - dx / 2 }, max = { x1 + dx / 2, y1 + dx / 2 } }
end

if p.clamp ~= "sandwich" and p.clamp ~= "fixed" then
  error("clamp must be \"sandwich\" or \"fixed\", not \"" .. tostring(p.clamp) .. "\"", 0)
end
if p.thickness ~= "pysph" and p.thickness ~= "exact" then
  error("thickness must be \"pysph\" or \"exact\", not \"" .. tostring(p.thickness) .. "\"", 0)
end
-- "exact" puts H/dx layers centred on the mid-plane, so the particles' cells
-- fill the thickness H that thin-plate theory assumes
local half = p.thickness == "exact" and (p.H - dx) / 2 or p.H / 2
local yt, yb = half, -half
local F = function(x)  -- the clamped-free beam's first mode, x from the root
  local kL = p.kL
  return (math.cos(kL) + math.cosh(kL)) * (math.cosh(k * x) - math.cos(k * x))
       + (math.sin(kL) - math.sinh(kL)) * (math.sinh(k * x) - math.sin(k * x))
end
local FL = F(p.L)
-- "fixed" makes the root a rigid clamp: the sandwiched particles are held
-- instead of being held only through their kernel coupling to the walls
local free_from = p.clamp == "fixed" and dx or -root
local plate = sim:body{ name = "plate", material = rubber, dx = dx,
  shape = box(free_from, p.L, yb, yt),
  velocity = function(x, y) if x > 0 then return 0, p.Vf * c0 * F(x) / FL end return 0, 0 end }
if p.clamp == "fixed" then
  sim:body{ name = "root", material = rubber, dx = dx, shape = box(-root, 0, yb, yt),
    fixed = true, velocity = { 0, 0 } }
end

local clamp = box(-root, 0, yt + dx, yt + layers * dx)            -- above
            + box(-root, 0, yb - layers * dx, yb - dx)            -- below
            + box(-root - layers * dx, -root - dx, yb - layers * dx, yt + layers * dx)  -- behind
sim:body{ name = "clamp", material = rubber, dx = dx, shape = clamp, fixed = true, velocity = { 0, 0 } }

-- the tip: the particle at x = L nearest the mid-plane, found once; its
-- transverse displacement from where it started
local tip, y0
sim:on_step{ every = 1, function(s)
  if not tip then
    local xs, ys = s:values("x", plate), s:values("y", plate)
    local best = math.huge
    for i = 1, #xs do
      local d = (xs[i] - p.L)^2 + ys[i]^2
      if d < best then best, tip, y0 = d, i, ys[i] end
    end
  end
  s:record("tip_y", s:mean("y", { body = plate, first = tip, count = 1 }) - y0)
  s:record("ke", s:kinetic_energy(plate))
end }

sim:run()

-- period from the upward zero crossings of the tip displacement (the tip
-- starts at y = 0 moving up: t = 0 is the first); amplitude from the extreme
-- of each half swing (between successive crossings either way), so that the
-- decay is read from the last complete swing whatever the period turns out to be
local t, y = sim:series("tip_y")
local crossings, swings, peak = { 0.0 }, {}, 0
for i = 2, #y do
  peak = math.max(peak, math.abs(y[i]))
  if (y[i - 1] < 0) ~= (y[i] < 0) then
    swings[#swings + 1] = peak
    peak = 0
    if y[i - 1] < 0 then
      crossings[#crossings + 1] = t[i - 1] + (t[i] - t[i - 1]) * (-y[i - 1]) / (y[i] - y[i - 1])
    end
  end
end
if #crossings >= 2 then
  local period = (crossings[#crossings] - crossings[1]) / (#crossings - 1)
  sim:report("period_s", period)
  sim:report("period_err", period / T - 1)
end
sim:report("period_exact_s", T)
if #swings >= 1 then sim:report("amplitude_first_m", swings[1]) end
if #swings >= 2 then
  -- the last complete swing over the first: 1 = no loss of amplitude
  sim:report("amplitude_decay", swings[#swings] / swings[1])
  sim:report("amplitude_decay_periods", (#swings - 1) / 2)
end
sim:report("periods_measured", math.max(#crossings - 1, 0))
