-- The Sedov-Taylor blast, 2-D (cylindrical, nu = 2): energy E per unit
-- length released at the origin of a cold ideal gas at rest (rho0 = 1,
-- gamma = 1.4). The shock is at R(t) = xi0 (E t^2 / rho0)^(1/4), with xi0
-- from the energy integral of the self-similar solution (L. I. Sedov,
-- Similarity and Dimensional Methods in Mechanics, 1959, ch. IV), computed
-- here by integrating the similarity equations from the strong-shock state
-- inwards (below); tests/regression/check_sedov.py checks xi0 and the
-- metrics against tools/exact.
--
--   sphlua decks/sedov.lua                      100 x 100 particles, variable h (20 s)
--   sphlua decks/sedov.lua smoothing=constant
--   sphlua decks/sedov.lua n=200
--
-- Set-up: the gas fills the square [-1/2, 1/2]^2 on the square lattice,
-- n sites a side (dx = 1 / n, mass rho0 dx^2 per unit depth); the energy
-- is spread over the sites within 2 blast_h of the origin with the weights
-- of a cubic spline of h = blast_h (a point source cannot be resolved; a
-- fixed blast_h makes the same source at every n), normalised so that
-- sum m e = E exactly; every other particle has e = e_floor (a cold but not
-- frozen gas: the sound speed is 1e-3 of the shock's speed at t_end). The
-- square's edges are free: at t_end = 0.1 the shock (R = 0.317) is far from
-- them.
--
-- Measured (shock radius error at t_end, blast_h = 0.02): variable h
-- +2.4 % at n = 50, -1.8 % at n = 100, -2.1 % at n = 150; constant h -7.5 %
-- at n = 50 and -16 % at n = 100 (its h, sized for the ambient gas, is too
-- large for the shell and far too small for the rarefied interior). With
-- the source shrinking with the lattice (blast_h = 0, i.e. dx) variable h
-- gives -2.3 % at n = 100 and -5.9 % at n = 150: a source of a dozen
-- particles leaves too much of the energy as heat in the core.
--
-- Metrics: the shock radius (the radial profile of the density, binned in
-- rings of width dx: the outermost crossing of the mean of the ambient
-- density and the profile's peak, i.e. the middle of the smeared jump) and
-- its error relative to the exact R(t_end), the radius and value of the peak
-- (the exact peak is (gamma + 1) / (gamma - 1) = 6 at R: a shock spread over
-- a few h cannot reach it), the energy's drift (sum m (e + v^2/2) - E), and
-- xi0.

local p = sph.params{
  n = 100,                  -- particles a side
  gamma = 1.4,
  E = 1.0, rho0 = 1.0,
  e_floor = 1e-5,
  blast_h = 0.02,           -- the deposit's kernel h (support 2 blast_h; 0: dx)
  t_end = 0.1,
  smoothing = "variable",   -- | "constant"
  hdx = 1.3,
  cfl = 0.3,
  alpha = 1.0, beta = 2.0,
  snapshots = 2,
}

local H = 0.5
local dx = 2 * H / p.n
local m = p.rho0 * dx * dx
local hb = p.blast_h > 0 and p.blast_h or dx

-- The blast's weights: a cubic spline of h = dx over the lattice sites
-- (origin + (k + 1/2) dx from the square's lower corner), summed here over
-- the sites so that the deposited energy is E to round-off.
local function w(x, y)
  local q = math.sqrt(x * x + y * y) / hb
  if q >= 2 then return 0 end
  if q >= 1 then return 0.25 * (2 - q) ^ 3 end
  return 1 - 1.5 * q * q + 0.75 * q ^ 3
end
local wsum = 0
for i = 0, p.n - 1 do
  for j = 0, p.n - 1 do wsum = wsum + w(-H + (i + 0.5) * dx, -H + (j + 0.5) * dx) end
end

local sim = sph.simulation{
  dim = 2, name = "sedov",
  hdx = p.hdx, cfl = p.cfl, t_end = p.t_end,
  smoothing = p.smoothing,
  viscosity = { alpha = p.alpha, beta = p.beta },
  output = { every = p.t_end / p.snapshots },
}
local gas = sph.material{ name = "gas", rho0 = p.rho0, eos = { kind = "ideal-gas", gamma = p.gamma } }
sim:body{ name = "gas", material = gas, dx = dx, shape = sph.rectangle{ min = { -H, -H }, max = { H, H } },
          rho = p.rho0, e = function(x, y) return p.e_floor + p.E * w(x, y) / (m * wsum) end }

sim:run()

-- xi0 from the similarity solution: with w = U - xi, c^2 = gamma P / G and
-- delta = 2 / (nu + 2), mass, momentum and entropy conservation give three
-- linear equations for (G', U', P') (tools/exact/sedov.py sets them out),
-- integrated in ln xi from xi = 1 (G = (gamma + 1) / (gamma - 1),
-- U = P = 2 / (gamma + 1)) to xi = 1e-7 by RK4; the energy integral
-- I = int_0^1 (G U^2 / 2 + P / (gamma - 1)) xi^(nu - 1) dxi gives
-- xi0 = (2 pi delta^2 I)^(-1/4).
local function sedov_xi0(g, nu)
  local delta = 2 / (nu + 2)
  local k = (delta - 1) / delta
  local function rhs(s, y)
    local xi = math.exp(s)
    local U, G, P = y[1], math.exp(y[2]), math.exp(y[3])
    local wv = U - xi
    local c2 = g * P / G
    local dU = (c2 * (nu - 1) * U / xi + 2 * k * P / G - k * U * wv) / (wv * wv - c2)
    local dlnG = -(dU + (nu - 1) * U / xi) / wv
    local dlnP = -2 * k / wv + g * dlnG
    local f = 0.5 * G * U * U + P / (g - 1)
    return { xi * dU, xi * dlnG, xi * dlnP, -f * xi ^ nu }
  end
  local y = { 2 / (g + 1), math.log((g + 1) / (g - 1)), math.log(2 / (g + 1)), 0 }
  local s1, steps = math.log(1e-7), 20000
  local hs = s1 / steps
  local s = 0
  for _ = 1, steps do
    local k1 = rhs(s, y)
    local y2, y3, y4 = {}, {}, {}
    for c = 1, 4 do y2[c] = y[c] + 0.5 * hs * k1[c] end
    local k2 = rhs(s + 0.5 * hs, y2)
    for c = 1, 4 do y3[c] = y[c] + 0.5 * hs * k2[c] end
    local k3 = rhs(s + 0.5 * hs, y3)
    for c = 1, 4 do y4[c] = y[c] + hs * k3[c] end
    local k4 = rhs(s + hs, y4)
    for c = 1, 4 do y[c] = y[c] + hs / 6 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]) end
    s = s + hs
  end
  local I = y[4]  -- the core below 1e-7 adds ~1e-14
  return (2 * math.pi * delta ^ 2 * I) ^ (-1 / (nu + 2))
end

local xi0 = sedov_xi0(p.gamma, 2)
local final = sim:state()
local t = final.time
local R_exact = xi0 * (p.E * t * t / p.rho0) ^ 0.25

-- The radial density profile in rings of width dx (volume-weighted means).
local x, y, rho, mass = final:values("x"), final:values("y"), final:values("rho"), final:values("m")
local nb = math.floor(H / dx)
local vs, ms = {}, {}
for b = 1, nb do vs[b], ms[b] = 0, 0 end
for i = 1, #x do
  local b = math.floor(math.sqrt(x[i] ^ 2 + y[i] ^ 2) / dx) + 1
  if b <= nb then
    vs[b] = vs[b] + mass[i] / rho[i]
    ms[b] = ms[b] + mass[i]
  end
end
local peak, peak_b = 0, 1
for b = 1, nb do
  if vs[b] > 0 and ms[b] / vs[b] > peak then peak, peak_b = ms[b] / vs[b], b end
end
local level = 0.5 * (p.rho0 + peak)
local R = nil
for b = nb - 1, peak_b, -1 do
  if vs[b] > 0 and vs[b + 1] > 0 then
    local ra, rb = ms[b] / vs[b], ms[b + 1] / vs[b + 1]
    if ra >= level then
      R = (b - 0.5 + (ra - level) / (ra - rb)) * dx
      break
    end
  end
end

local e, vx, vy = final:values("e"), final:values("vx"), final:values("vy")
local energy = 0
for i = 1, #x do energy = energy + mass[i] * (e[i] - p.e_floor + 0.5 * (vx[i] ^ 2 + vy[i] ^ 2)) end

sim:report("t", t)
sim:report("xi0", xi0)
sim:report("shock_radius", R or 0 / 0)
sim:report("shock_radius_exact", R_exact)
sim:report("shock_radius_err", R and R / R_exact - 1 or 0 / 0)
sim:report("peak_density", peak)
sim:report("peak_radius", (peak_b - 0.5) * dx)
sim:report("energy_err", energy / p.E - 1)
sim:report("dx", dx)
