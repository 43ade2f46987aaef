-- P5 (docs/validation.md): 3-D Taylor bar, a copper cylinder (length 32.4 mm,
-- radius 3.2 mm) at 227 m/s onto a rigid frictionless wall; von Mises with
-- linear hardening (yield 0.4 GPa, H = 0.1 GPa), as SPHinXsys runs it. The
-- literature's final length is 21.4 to 21.5 mm: a sanity band, not an exact
-- answer.
--
--   sphlua decks/taylor3d.lua                         dx = 0.4 mm, 16,848 particles
--   sphlua decks/taylor3d.lua dx=0.0002 --progress    about 1.3e5 particles
--   sphlua decks/taylor3d.lua correction=off
--   sphlua decks/taylor3d.lua eos=mie-grueneisen      copper's Hugoniot instead of the linear EOS
--   sphlua decks/taylor3d.lua wall=wall               a compression-only wall (docs/contact.md)
--
-- The wall is a frictionless mirror plane at z = 0, bonded by default (it
-- acts in tension too, as the deck's references were computed); the bar's
-- first layer sits half a spacing above it.

local p = sph.params{
  L = 0.0324, R = 0.0032, dx = 0.0004,
  v0 = 227.0,
  rho0 = 8930.0, E = 117e9, nu = 0.35, yield = 0.4e9, hardening = 0.1e9,
  eos = "linear",                        -- | "mie-grueneisen" (C, S, Gamma below)
  C = 3940.0, S = 1.49, Gamma = 1.96,
  hdx = 1.3, kernel = "cubic-spline",
  integrator = "leapfrog",   -- | "predictor-corrector"
  av = true, alpha = 1.0, beta = 1.0,
  correction = "shaw-reid", lambda = 1.0, form = "paper",
  limiter = "shock", limiter_xi = 0.1,  -- the correction's shock limiter: "shock" | "none" (moves shocks)
  switch = "none",
  wall = "bonded",        -- plane kind: "bonded" | "wall" (compression-only, docs/contact.md)
  cfl = 0.3,
  t_end = 9e-5,           -- at rest by about 80 us
  snapshots = 10,
}

local mu = p.E / (2 * (1 + p.nu))
local K = p.E / (3 * (1 - 2 * p.nu))

local sim = sph.simulation{
  dim = 3, name = "taylor3d",
  kernel = p.kernel, integrator = p.integrator, hdx = p.hdx, cfl = p.cfl,
  t_end = p.t_end,
  viscosity = p.av and { alpha = p.alpha, beta = p.beta, switch = p.switch } or false,
  correction = p.correction == "off" and "off" or { kind = p.correction, lambda = p.lambda, form = p.form,
                                                    limiter = p.limiter, shock_xi = p.limiter_xi },
  output = { every = p.t_end / p.snapshots },
}

local eos
if p.eos == "linear" then eos = { kind = "linear", K = K }
elseif p.eos == "mie-grueneisen" then eos = { kind = "mie-grueneisen", C = p.C, S = p.S, Gamma = p.Gamma }
else error("eos must be 'linear' or 'mie-grueneisen', not '" .. p.eos .. "'", 0) end

local copper = sph.material{ name = "copper", rho0 = p.rho0, eos = eos,
  strength = { kind = "von-mises", mu = mu, yield = p.yield, hardening = p.hardening } }

local dx = p.dx
-- a lattice symmetric about the axis: x, y = -R + (k + 1/2) dx'
local bar = sim:body{ name = "bar", material = copper, dx = dx,
  shape = sph.cylinder{ base = { 0, 0, 0 }, axis = { 0, 0, 1 }, radius = p.R, length = p.L },
  origin = { -dx * math.floor(p.R / dx + 0.5), -dx * math.floor(p.R / dx + 0.5), 0 },
  velocity = { 0, 0, -p.v0 } }
sim:plane{ name = "wall", point = { 0, 0, 0 }, normal = { 0, 0, 1 }, kind = p.wall, slip = "free-slip" }

local ke0
sim:on_step{ every = 20, function(s)
  local ke = s:kinetic_energy()
  ke0 = ke0 or ke
  s:record("ke_fraction", ke / ke0)
  s:record("length_mm", (s:max("z") - s:min("z") + dx) * 1e3)
end }

sim:run()

local final = sim:state()
local zmin = final:min("z")
local length = final:max("z") - zmin + dx
-- the footprint: the particles of the first layer
local xs, ys, zs = final:values("x"), final:values("y"), final:values("z")
local r = 0
for i = 1, #xs do
  if zs[i] < zmin + 0.5 * dx then r = math.max(r, math.sqrt(xs[i] ^ 2 + ys[i] ^ 2)) end
end
local _, kef = sim:series("ke_fraction")
sim:report("final_length_mm", length * 1e3)
sim:report("final_length_err", length / 21.4e-3 - 1)
sim:report("footprint_radius_mm", (r + dx / 2) * 1e3)
sim:report("ke_fraction_final", kef[#kef])
sim:report("max_eps_p", final:max("eps_p"))
