-- P4 (docs/validation.md): Taylor bar in 2-D plane strain, the paper's second
-- problem (Libersky et al. 1993 parameters, as in PySPH's taylor_bar.py, with
-- S = 1.8 where PySPH's script writes 1800). A steel bar hits a rigid
-- wall (frictionless unless friction= is given) at 200 m/s, mushrooms and comes to rest.
--
--   sphlua decks/taylor2d.lua                   AV + correction
--   sphlua decks/taylor2d.lua correction=off v0=221
--   sphlua decks/taylor2d.lua dx=0.00019 --progress
--   sphlua decks/taylor2d.lua friction=0.3      Coulomb friction on the wall
--   sphlua decks/taylor2d.lua planar=plane-stress   a thin sheet instead of a slab
--   sphlua decks/taylor2d.lua rotation=30    the lattice turned by 30 degrees
--   sphlua decks/taylor2d.lua lattice=hexagonal rotation=45
--   sphlua decks/taylor2d.lua wall=wall         a compression-only wall (docs/contact.md)
--   sphlua decks/taylor2d.lua wall=body         no plane: the bar meets its mirror image
--   sphlua decks/taylor2d.lua hdx=1.3           a narrower kernel (see below)
--
-- The wall is a mirror plane at y = 0, bonded by default (it acts in
-- tension too, as the deck's references were computed); the bar's first
-- row sits half a spacing above it. A rotated or hexagonal lattice has
-- sites at any distance from the bar's face: its bar starts 0.3 dx above
-- the wall (clear of the plane check's dx/4), the same length and width.
-- tools/lattice_taylor.py measures how the final shape depends on the
-- lattice (results/lattice_rotation/).

local p = sph.params{
  W = 0.0076, L = 0.0254, dx = 0.000384848,
  v0 = 200.0,
  rho0 = 7850.0, mu = 80e9, yield = 0.6e9,
  C = 3630.0, S = 1.8, Gamma = 1.81,
  hdx = 2.0, kernel = "cubic-spline",
  integrator = "leapfrog",   -- | "predictor-corrector"
  av = true, alpha = 1.0, beta = 1.0,
  correction = "shaw-reid", lambda = 1.0, form = "paper",
  limiter = "shock", limiter_xi = 0.1,  -- the correction's shock limiter: "shock" | "none" (moves shocks)
  xsph = 0.0,
  friction = 0.0,            -- Coulomb coefficient of the wall; 0 = frictionless
  wall = "bonded",           -- plane kind: "bonded" | "wall" (compression-only, docs/contact.md)
                             -- | "body": no plane, the bar's mirror image as a second bar (contact between bodies)
  planar = "plane-strain",   -- | "plane-stress"
  gradient_correction = false,  -- Randles-Libersky correction of the velocity gradient
  cfl = 0.3,
  lattice = "square",        -- | "hexagonal"
  rotation = 0.0,            -- lattice rotation [degrees]
  t_end = 8e-5,
  snapshots = 20,
}

local sim = sph.simulation{
  dim = 2, name = "taylor2d", planar = p.planar,
  kernel = p.kernel, integrator = p.integrator, hdx = p.hdx, cfl = p.cfl,
  t_end = p.t_end,
  viscosity = p.av and { alpha = p.alpha, beta = p.beta } or false,
  correction = p.correction == "off" and "off" or { kind = p.correction, lambda = p.lambda, form = p.form,
                                                    limiter = p.limiter, shock_xi = p.limiter_xi },
  xsph = p.xsph > 0 and { eps = p.xsph } or false,
  gradient_correction = p.gradient_correction,
  output = { every = p.t_end / p.snapshots },
}

local steel = sph.material{ name = "steel", rho0 = p.rho0,
  eos = { kind = "mie-grueneisen", C = p.C, S = p.S, Gamma = p.Gamma },
  strength = { kind = "von-mises", mu = p.mu, yield = p.yield } }

local dx = p.dx
-- PySPH's lattice: numpy.arange(-W/2, W/2 + dx, dx) across the bar (21
-- points at the default dx, so the bar is 21 dx wide in particles) and
-- arange(4 dx, L + 4 dx, dx) along it
local nx = math.ceil((p.W + dx) / dx - 1e-9)
local ny = math.ceil(p.L / dx - 1e-9)
local default_lattice = p.lattice == "square" and p.rotation == 0
local lift = default_lattice and 0 or 0.3 * dx
local bar = sim:body{ name = "bar", material = steel, dx = dx,
  shape = sph.rectangle{ min = { -p.W / 2 - dx / 2, lift }, max = { -p.W / 2 + (nx - 0.5) * dx, ny * dx + lift } },
  lattice = not default_lattice and { kind = p.lattice, rotation = p.rotation } or nil,
  velocity = { 0, -p.v0 } }
if p.wall == "body" then
  -- two bars meet as a bar meets a frictionless wall that cannot pull
  if not default_lattice then error("wall = \"body\" takes the default lattice only (its image is filled from the other side)") end
  if p.friction > 0 then error("wall = \"body\" is frictionless: friction applies to a plane") end
  sim:body{ name = "image", material = steel, dx = dx,
    shape = sph.rectangle{ min = { -p.W / 2 - dx / 2, -ny * dx }, max = { -p.W / 2 + (nx - 0.5) * dx, 0 } },
    velocity = { 0, p.v0 } }
else
  sim:plane{ name = "wall", point = { 0, 0 }, normal = { 0, 1 }, kind = p.wall, slip = "free-slip", friction = p.friction }
end

-- The bar's length is its particles' extent plus what the extent misses at
-- the two ends, taken at the start: dx on the square lattice (half a
-- spacing at each end), less on a rotated one, whose extreme sites lie
-- nearer the faces (the extent plus dx would read a 30-degree bar 1.4 %
-- long before it moves).
local ke0, end_gaps
sim:on_step{ every = 20, function(s)
  local ke = s:kinetic_energy(bar)
  ke0 = ke0 or ke
  end_gaps = end_gaps or ny * dx - (s:max("y", bar) - s:min("y", bar))
  s:record("ke_fraction", ke / ke0)
  s:record("length", s:max("y", bar) - s:min("y", bar) + end_gaps)
end }

-- the heat friction makes (its power integrated over time)
local heat, last_t, last_power = 0.0, 0.0, 0.0
if p.friction > 0 then
  sim:on_step{ every = 1, function(s)
    local power = s:sum("friction_power")
    heat = heat + 0.5 * (power + last_power) * (s.time - last_t)
    last_t, last_power = s.time, power
  end }
end

sim:run()

local final = sim:state()
local ymin = final:min("y", bar)
local length = final:max("y", bar) - ymin + end_gaps
-- the face: the particles of the first two rows
local xs, ys = final:values("x", bar), final:values("y", bar)
local lo, hi = math.huge, -math.huge
for i = 1, #xs do
  if ys[i] < ymin + 1.5 * dx then lo, hi = math.min(lo, xs[i]), math.max(hi, xs[i]) end
end
local face = hi - lo + dx
local _, kef = sim:series("ke_fraction")
sim:report("final_length", length / (ny * dx))
sim:report("final_length_mm", length * 1e3)
sim:report("face_width", face / (nx * dx))
sim:report("face_width_mm", face * 1e3)
sim:report("ke_fraction_final", kef[#kef])
sim:report("max_eps_p", final:max("eps_p", bar))
if p.friction > 0 then sim:report("friction_heat_fraction", heat / ke0) end
