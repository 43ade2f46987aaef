-- An elastic body dropped onto a rigid wall (docs/contact.md): a rod end-on
-- in 1-D, a disc (a long cylinder, plane strain) in 2-D, a sphere in 3-D.
-- It should bounce back with the speed it came in at (the quasi-static
-- theories: all kinetic energy returns), after the contact time of 1-D wave
-- theory (rod: 2 L / c0) or of Hertz (sphere: Hertz point contact; disc:
-- Hertz line contact, whose approach is logarithmic). A wall that holds
-- tension, or dissipation that acts on the slow contact, shows here.
--
--   sphlua decks/drop.lua                          sphere, 10 particles per radius, AV off
--   sphlua decks/drop.lua dim=2 av=true switch=shock   disc, AV with the shock switch
--   sphlua decks/drop.lua dim=1 n=200              rod of 400 particles
--   sphlua decks/drop.lua offset=1                 start a full spacing off the wall
--   sphlua decks/drop.lua wall=bonded              a wall that holds tension (the body sticks)
--   sphlua decks/drop.lua dim=1 wall=body          the rod strikes its mirror image, a second rod
--   sphlua decks/drop.lua dim=2 lattice=shells     a disc of concentric rings: a round surface
--
-- The lowest row of particles starts `offset` spacings above the wall (0.5:
-- the body's surface, half a spacing below that row, on the wall). The
-- rebound must not depend on it: a compression-only wall closes only when a
-- particle comes within half a spacing of it.

local p = sph.params{
  dim = 3,
  R = 0.01,                -- radius [m] (rod: half its length)
  n = 10,                  -- particles per radius (rod: per half length)
  E = 1e7, nu = 0.3, rho0 = 1000.0,   -- an elastic polymer; dim = 1: uniaxial stress, K = E
  v0 = 2.0,                -- impact speed [m/s]
  offset = 0.5,            -- height of the lowest particle row above the wall, in spacings
  wall = "wall",           -- plane kind: "wall" (compression-only) | "bonded" | "symmetry";
                           -- "body": no plane, the body's mirror image as a second body (body-body contact)
  av = false, alpha = 1.0, beta = 1.0,
  switch = "none",         -- "none" | "morris-monaghan" | "balsara" | "shock"
  alpha_min = 0.1,
  correction = "off", lambda = 1.0, form = "paper",
  limiter = "shock", limiter_xi = 0.1,  -- the correction's shock limiter: "shock" | "none" (moves shocks)
  artificial_stress = 0.0,   -- eps; 0 = off (dim > 1: needs the strength the deck gives)
  integrator = "leapfrog",
  lattice = "cubic",       -- "cubic" (square in 2-D) | "hexagonal" (2-D) | "fcc" | "hcp" (3-D) | "shells" (round surface)
  rotation = 0.0,          -- lattice rotation [degrees]: 2-D about z; 3-D about the axis (1, 1, 0)
  kernel = "cubic-spline", -- | "wendland-c2"
  hdx = 1.3, cfl = 0.25,    -- 0.25: the leapfrog's energy error below 1e-3 on the coarse rod
  t_end_factor = 2.0,      -- end time: the exact contact time times this, after the first touch
  snapshots = 10,
}

local dim, R, dx = p.dim, p.R, p.R / p.n
if dim ~= 1 and dim ~= 2 and dim ~= 3 then error("dim must be 1, 2 or 3") end
if p.offset < 0.5 then error("offset must be >= 0.5 (a lower row would start inside the wall)") end
local K, mu
if dim == 1 then
  K = p.E
else
  K = p.E / (3 * (1 - 2 * p.nu))
  mu = p.E / (2 * (1 + p.nu))
end

-- ---- the exact answer: contact time (the rebound speed is v0) ----

-- composite Gauss-Legendre (5 points) over [a, b] in `panels` panels
local gx = { 0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640, 0.9061798459386640 }
local gw = { 0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891, 0.2369268850561891 }
local function integrate(f, a, b, panels)
  local h, sum = (b - a) / panels, 0
  for k = 0, panels - 1 do
    local m = a + (k + 0.5) * h
    for q = 1, 5 do sum = sum + gw[q] * f(m + 0.5 * h * gx[q]) end
  end
  return 0.5 * h * sum
end

-- Hertz point contact (Johnson 1985, 11.4): F = 4/3 E* sqrt(R) d^(3/2);
-- t_c = 2 (d_max / v) int_0^1 dx / sqrt(1 - x^(5/2)), with x = 1 - s^2 to
-- take the square-root end singularity out of the integrand
local function hertz_sphere(m, Rs, Es, v)
  local d_max = (15 * m * v * v / (16 * Es * math.sqrt(Rs))) ^ 0.4
  local I = integrate(function(s)
    local q = 1 - (1 - s * s) ^ 2.5
    return q > 0 and 2 * s / math.sqrt(q) or 2 / math.sqrt(2.5)
  end, 0, 1, 400)
  return 2 * d_max / v * I, d_max
end

-- Hertz line contact of a disc on a rigid flat, per unit length (Johnson
-- 1985, 5.6): half-width a^2 = 4 F R / (pi E*), approach
-- d = F / (pi E*) (2 ln(4R/a) - 1), stored energy W = F^2 / (pi E*) (ln(4R/a) - 3/4);
-- W(F_max) = m v^2 / 2, t_c = 2 int_0^F_max (dd/dF) dF / sqrt(v^2 - 2 W(F) / m)
local function hertz_disc(m, Rs, Es, v)
  local function a(F) return math.sqrt(4 * F * Rs / (math.pi * Es)) end
  local function W(F) return F > 0 and F * F / (math.pi * Es) * (math.log(4 * Rs / a(F)) - 0.75) or 0 end
  local function compliance(F) return (2 * math.log(4 * Rs / a(F)) - 2) / (math.pi * Es) end
  local ke = 0.5 * m * v * v
  local lo, hi = 0, (4 * Rs / math.exp(1)) ^ 2 * math.pi * Es / (4 * Rs)  -- a = 4R/e: d(F) stops growing
  if W(hi) <= ke then error("the impact is too strong for Hertz line contact (contact half-width near R)") end
  for _ = 1, 200 do
    local mid = 0.5 * (lo + hi)
    if W(mid) < ke then lo = mid else hi = mid end
  end
  local Fm = 0.5 * (lo + hi)
  -- F = Fm (1 - s^2); the log singularity of the compliance at F = 0 (s = 1)
  -- sits in panels graded towards s = 1
  local function f(s)
    local F = Fm * (1 - s * s)
    local v2 = v * v - 2 * W(F) / m
    if s == 0 or v2 <= 0 then return 2 * Fm * compliance(Fm) / math.sqrt(2 * Fm * Fm * compliance(Fm) / m) end
    return 2 * Fm * s * compliance(F) / math.sqrt(v2)
  end
  local total, x0 = 0, 0
  for k = 1, 40 do
    local x1 = 1 - 0.5 ^ k
    total = total + integrate(f, x0, x1, 20)
    x0 = x1
  end
  return 2 * total, Fm
end

-- ---- the scene ----

-- The exact contact time of a body of mass m and radius Rs (the rod: 2 L / c0,
-- c0 = sqrt(E / rho0)); E* = E / (1 - nu^2) against a rigid wall.
local function exact_contact_time(m, Rs)
  if dim == 1 then return 2 * (2 * R) / math.sqrt(p.E / p.rho0) end
  local Es = p.E / (1 - p.nu * p.nu)
  if dim == 2 then return (hertz_disc(m, Rs, Es, p.v0)) end
  return (hertz_sphere(m, Rs, Es, p.v0))
end
local volume = dim == 1 and 2 * R or (dim == 2 and math.pi * R * R or 4 / 3 * math.pi * R ^ 3)
-- the end time from the ideal body; the error below from the particles' own mass
local t_flight = (p.offset - 0.5) * dx / p.v0
local t_end = t_flight + p.t_end_factor * exact_contact_time(p.rho0 * volume, R)

local sim = sph.simulation{
  dim = dim, name = "drop", integrator = p.integrator, hdx = p.hdx, cfl = p.cfl,
  kernel = p.kernel ~= "cubic-spline" and p.kernel or nil,
  t_end = t_end,
  viscosity = p.av and { alpha = p.alpha, beta = p.beta, switch = p.switch, alpha_min = p.alpha_min } or false,
  correction = p.correction == "off" and "off" or { kind = p.correction, lambda = p.lambda, form = p.form,
                                                    limiter = p.limiter, shock_xi = p.limiter_xi },
  artificial_stress = p.artificial_stress > 0 and { eps = p.artificial_stress, n = 4 } or false,
  output = { every = t_end / p.snapshots },
}
local mat = sph.material{ name = "elastic", rho0 = p.rho0, eos = { kind = "linear", K = K },
  strength = dim > 1 and { kind = "elastic", mu = mu } or nil }

-- The wall is the plane through 0 normal to the last axis; the body's centre
-- sits R + (offset - 1/2) dx above it, so its lowest row is offset dx up.
local h0 = R + (p.offset - 0.5) * dx
local shape, down
if dim == 1 then
  shape, down = sph.segment{ from = h0 - R, to = h0 + R }, { -p.v0 }
elseif dim == 2 then
  shape, down = sph.disc{ center = { 0, h0 }, radius = R }, { 0, -p.v0 }
else
  shape, down = sph.sphere{ center = { 0, 0, h0 }, radius = R }, { 0, 0, -p.v0 }
end
-- the lattice: given only when not the plain axis-aligned one (its bottom row
-- is a flat facet some sqrt(8 R dx) wide where it meets the wall)
local lattice
if p.lattice ~= "cubic" or p.rotation ~= 0 then
  if dim == 1 then error("lattice and rotation do not apply in 1-D") end
  local kind = (p.lattice == "cubic" and dim == 2) and "square" or p.lattice
  lattice = { kind = kind, rotation = dim == 2 and p.rotation or { axis = { 1, 1, 0 }, angle = p.rotation } }
end
local ball = sim:body{ name = "ball", material = mat, dx = dx, shape = shape, velocity = down, lattice = lattice }
-- The wall, or (wall = "body") the body's mirror image in it as a second
-- body: the two meet by the contact between bodies, as the mirror's ghosts
-- meet the body on a compression-only wall.
local image
if p.wall == "body" then
  local ishape, up
  if dim == 1 then
    ishape, up = sph.segment{ from = -h0 - R, to = -h0 + R }, { p.v0 }
  elseif dim == 2 then
    ishape, up = sph.disc{ center = { 0, -h0 }, radius = R }, { 0, p.v0 }
  else
    ishape, up = sph.sphere{ center = { 0, 0, -h0 }, radius = R }, { 0, 0, p.v0 }
  end
  if lattice then error("wall = \"body\" takes the default lattice only (its image is filled from the other side)") end
  image = sim:body{ name = "image", material = mat, dx = dx, shape = ishape, velocity = up }
else
  local origin = { 0, 0, 0 }
  local normal = { 0, 0, 0 }
  normal[dim] = 1
  sim:plane{ name = "wall", point = { table.unpack(origin, 1, dim) }, normal = { table.unpack(normal, 1, dim) },
             kind = p.wall }
end
-- the force on the body from the wall (or from its image)
local function wall_force(s)
  if image then return s:contact_force(ball)[dim] end
  return s:wall_force("wall", ball)[dim]
end

-- ---- diagnostics, every step ----

local mass, ke0
local E0, drift, e_min, ie_min = nil, 0, math.huge, math.huge
local peak, t_first, t_last = 0, nil, nil
sim:on_step{ every = 1, function(s)
  mass = mass or s:sum("m", ball)
  ke0 = ke0 or 0.5 * mass * p.v0 * p.v0
  local f = wall_force(s)
  s:record("wall_force", f)
  s:record("ke", image and s:kinetic_energy(ball) or s:kinetic_energy())
  local E = s:total_energy()
  E0 = E0 or E
  drift = math.max(drift, math.abs(E / E0 - 1))
  e_min = math.min(e_min, s:min("e"))
  ie_min = math.min(ie_min, s:internal_energy())
  if f > peak then peak = f end
  s:record("velocity", s:momentum(ball)[dim] / mass)
  s:record("total_energy", E)
end }

sim:run()

-- contact: from the first to the last time the wall force exceeds 1e-3 of its peak
local t, F = sim:series("wall_force")
for i = 1, #t do
  if F[i] > 1e-3 * peak then
    t_first = t_first or t[i]
    t_last = t[i]
  end
end
local final = sim:state()
local v_out = final:momentum(ball)[dim] / mass
local p_out = final:momentum(ball)
local rigid = 0
for d = 1, dim do rigid = rigid + p_out[d] ^ 2 end
rigid = 0.5 * rigid / mass
local t_contact = (t_first and t_last) and (t_last - t_first) or 0
-- the particles' volume gives the body's radius (a lattice disc or sphere is not exactly R)
local Rs = dim == 1 and R or (dim == 2 and math.sqrt(mass / p.rho0 / math.pi) or (3 * mass / p.rho0 / (4 * math.pi)) ^ (1 / 3))
local t_exact = exact_contact_time(mass, Rs)
sim:report("radius_effective_m", Rs)
sim:report("particles_per_radius", p.n)
-- after the release the body flies freely and rings: its kinetic energy
-- swaps with strain energy, so the free flight's mean kinetic energy is
-- what came back as motion (rigid and vibration); the rigid part alone is
-- the restitution squared
local tk, ke = sim:series("ke")
local ke_sum, ke_n = 0, 0
for i = 1, #tk do
  if t_last and tk[i] > t_last then ke_sum, ke_n = ke_sum + ke[i], ke_n + 1 end
end
sim:report("ke_recovery", rigid / ke0)
sim:report("restitution", v_out / p.v0)
sim:report("ke_total_recovery", ke_n > 0 and ke_sum / ke_n / ke0 or 0)
sim:report("rebound_velocity", v_out)
sim:report("rebound_velocity_err", v_out / p.v0 - 1)
sim:report("contact_time_s", t_contact)
sim:report("contact_time_exact_s", t_exact)
sim:report("contact_time_err", t_contact / t_exact - 1)
sim:report("peak_wall_force", peak)
sim:report("released", (wall_force(final) == 0 and v_out > 0) and 1 or 0)
sim:report("energy_drift_max", drift)
sim:report("min_specific_internal_energy", e_min)
sim:report("min_internal_energy_J", ie_min)
sim:report("vibration_fraction", ((image and final:total_energy(ball) or final:total_energy()) - rigid) / ke0)
-- the part of the vibration's kinetic energy below two spacings: each
-- particle's velocity against the mean of its cell of 2 dx (what a smooth
-- mode of the body does not have; a particle-scale mode, such as rows
-- pairing under compression near the wall, has little else)
local axes = { "x", "y", "z" }
local vel = { "vx", "vy", "vz" }
local X, V = {}, {}
for d = 1, dim do X[d], V[d] = final:values(axes[d], ball), final:values(vel[d], ball) end
local M = final:values("m", ball)
local cells = {}
for i = 1, #M do
  local key = ""
  for d = 1, dim do key = key .. math.floor(X[d][i] / (2 * dx)) .. "," end
  local c = cells[key]
  if not c then c = { m = 0, p = { 0, 0, 0 } }; cells[key] = c end
  c.m = c.m + M[i]
  for d = 1, dim do c.p[d] = c.p[d] + M[i] * V[d][i] end
  cells[i] = c
end
local ke_small = 0
for i = 1, #M do
  local c = cells[i]
  for d = 1, dim do ke_small = ke_small + 0.5 * M[i] * (V[d][i] - c.p[d] / c.m) ^ 2 end
end
sim:report("vibration_particle_scale", ke_small / ke0)
