-- Noh's cylindrical implosion (W. F. Noh, J. Comput. Phys. 72 (1987) 78),
-- 2-D ideal gas: a cold disc (p = 0, e = 0, density rho0) whose every point
-- moves at u0 towards the centre. A shock stands up on the axis and runs out
-- at D = u0 (gamma - 1) / 2; behind it the gas is at rest with e = u0^2 / 2 and
-- density rho0 ((gamma + 1) / (gamma - 1))^2 (16 for gamma = 5/3): the strong
-- shock's jump of 4 on top of the inflow's geometric compression, rho0 (1 +
-- u0 t / r) ahead of the shock (4 at the shock). The exact solution is the
-- few lines below; tests/regression/check_noh.py checks the deck's against
-- tools/exact and the metrics against the snapshot.
--
--   sphlua decks/noh_cylindrical.lua                   50 particles per radius, variable h
--   sphlua decks/noh_cylindrical.lua n=100
--   sphlua decks/noh_cylindrical.lua smoothing=constant
--
-- Set-up: the disc r < 1 on concentric rings of particles (lattice =
-- "shells": radii (k + 1/2) dx, every ring with the whole number of sites
-- nearest to its circumference over dx), so that the inflow converges on the
-- axis as evenly as a lattice can; v = -u0 r / |r|. The rim is free: the gas
-- is cold, so nothing but a thinner density happens there, and by t_end = 0.6
-- the shock (at 0.2) and the inflow it meets (from r < 0.8 at the start) are
-- far from it. Variable h: the shocked gas is 16 times denser than the inflow.
--
-- Measured (variable h; rho_post, shock radius, L1 density errors): n = 25
-- -15 %, +12 %, 9.3 %; n = 50 -3.6 %, +4.0 %, 3.2 %; n = 100 +0.7 %, +1.4 %,
-- 1.5 %: converging, the L1 error at order 1.1 to 1.5. Constant h at n = 50:
-- -16 %, +9.5 %, 8.3 % (an h sized for the inflow spans 4 spacings of the
-- shocked gas, which is 16 times denser).
--
-- Metrics (radial, about the axis): rho_post (the volume-weighted mean
-- density over 0.3 to 0.8 of the exact shock radius: inside it is the wall
-- heating on the axis, Noh's start-up error), rho_post_err against the exact
-- 16 rho0, the shock radius (the outermost radius where the density, averaged
-- over rings of width dx, crosses the mean of the exact pre- and post-shock
-- densities at the shock) and its error relative to D t, the L1 error of the
-- density over r < 2 D t relative to the post-shock density, and
-- u_post_max, the largest radial speed behind the shock over u0 (0 exactly).

local p = sph.params{
  n = 50,                   -- particles per radius
  gamma = 5 / 3,
  u0 = 1.0, rho0 = 1.0,
  t_end = 0.6,
  smoothing = "variable",   -- | "constant"
  hdx = 1.3,
  cfl = 0.15,               -- as decks/noh.lua: the leapfrog's error at the shock
  av = true, alpha = 1.0, beta = 2.0,
  switch = "none",          -- | "morris-monaghan" | "balsara" | "shock"
  correction = "off",       -- | "shaw-reid"
  form = "paper",           -- | "conservative" | "shepard"
  limiter = "shock",        -- | "none"
  limiter_xi = 0.1,
  snapshots = 4,
}

local R = 1.0
local dx = R / p.n
local sim = sph.simulation{
  dim = 2, name = "noh_cylindrical",
  hdx = p.hdx, cfl = p.cfl, t_end = p.t_end,
  smoothing = p.smoothing,
  viscosity = p.av and { alpha = p.alpha, beta = p.beta, switch = p.switch } or false,
  correction = p.correction == "off" and "off" or { kind = p.correction, form = p.form, limiter = p.limiter, shock_xi = p.limiter_xi },
  output = { every = p.t_end / p.snapshots },
}
local gas = sph.material{ name = "gas", rho0 = p.rho0, eos = { kind = "ideal-gas", gamma = p.gamma } }
sim:body{ name = "gas", material = gas, dx = dx, shape = sph.disc{ center = { 0, 0 }, radius = R },
          lattice = "shells", rho = p.rho0, e = 0,
          velocity = function(x, y)
            local r = math.sqrt(x * x + y * y)
            if r == 0 then return 0, 0 end
            return -p.u0 * x / r, -p.u0 * y / r
          end }

sim:run()

-- The exact solution (cylindrical, d = 2).
local g = p.gamma
local D = 0.5 * (g - 1) * p.u0
local jump = (g + 1) / (g - 1)
local rho2 = p.rho0 * jump ^ 2
local function exact_rho(r, t)
  if r < D * t then return rho2 end
  return p.rho0 * (1 + p.u0 * t / r)
end

local final = sim:state()
local t = final.time
local x, y = final:values("x"), final:values("y")
local vx, vy = final:values("vx"), final:values("vy")
local rho, m = final:values("rho"), final:values("m")
local rs = D * t
local l1, vol, plateau_m, plateau_v, u_post = 0, 0, 0, 0, 0
local nbin = math.floor(2 * rs / dx) + 1
local bin_m, bin_v = {}, {}
for k = 1, nbin do bin_m[k], bin_v[k] = 0, 0 end
for i = 1, #x do
  local r = math.sqrt(x[i] ^ 2 + y[i] ^ 2)
  local v = m[i] / rho[i]
  if r <= 2 * rs then
    vol = vol + v
    l1 = l1 + v * math.abs(rho[i] - exact_rho(r, t))
    local k = math.floor(r / dx) + 1
    if k <= nbin then bin_m[k], bin_v[k] = bin_m[k] + m[i], bin_v[k] + v end
  end
  if r >= 0.3 * rs and r <= 0.8 * rs then
    plateau_m, plateau_v = plateau_m + m[i], plateau_v + v
    local ur = r > 0 and (vx[i] * x[i] + vy[i] * y[i]) / r or 0
    u_post = math.max(u_post, math.abs(ur) / p.u0)
  end
end
local rho_post = plateau_m / plateau_v

-- Shock: the outermost ring whose mean density is above the mid level
-- between the exact densities either side of the shock, interpolated to the
-- next ring out.
local level = 0.5 * (p.rho0 * (1 + p.u0 * t / rs) + rho2)
local shock = nil
for k = nbin - 1, 1, -1 do
  local a = bin_v[k] > 0 and bin_m[k] / bin_v[k] or 0
  local b = bin_v[k + 1] > 0 and bin_m[k + 1] / bin_v[k + 1] or 0
  if a >= level and b < level then
    shock = (k - 0.5 + (a - level) / (a - b)) * dx
    break
  end
end

sim:report("t", t)
sim:report("rho_post", rho_post)
sim:report("rho_post_exact", rho2)
sim:report("rho_post_err", rho_post / rho2 - 1)
sim:report("p_post_exact", (g - 1) * rho2 * 0.5 * p.u0 ^ 2)
sim:report("shock_position", shock or 0 / 0)
sim:report("shock_position_exact", rs)
sim:report("shock_position_err", shock and (shock - rs) / rs or 0 / 0)
sim:report("l1_rho_rel", l1 / vol / rho2)
sim:report("u_post_max", u_post)
sim:report("dx", dx)
