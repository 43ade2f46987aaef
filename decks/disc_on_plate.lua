-- A steel disc strikes an aluminium plate lying on a rigid floor (2-D, plane strain).
-- The tutorial deck of README.md: run it with
--   sphlua decks/disc_on_plate.lua            and try  v0=200  or  correction=off
local p = sph.params{ v0 = 100.0, dx = 0.4e-3, t_end = 50e-6, correction = "conservative" }

-- Materials: an equation of state for the pressure, a strength model for the shear.
local steel = sph.material{ name = "steel", rho0 = 7900,
  eos = { kind = "mie-grueneisen", C = 4600, S = 1.49, Gamma = 2.17 },
  strength = { kind = "von-mises", mu = 85e9, yield = 1.0e9 } }
local aluminium = sph.material{ name = "aluminium", rho0 = 2785,
  eos = { kind = "mie-grueneisen", C = 5328, S = 1.338, Gamma = 2.0 },
  strength = { kind = "von-mises", mu = 27.6e9, yield = 0.3e9 } }

-- The simulation and its options: AV with the Shaw-Reid correction (conservative form).
local sim = sph.simulation{ dim = 2, name = "disc_on_plate", t_end = p.t_end,
  viscosity = { alpha = 1, beta = 1 },
  correction = p.correction == "off" and "off" or { kind = "shaw-reid", form = p.correction },
  output = { every = p.t_end / 20 } }

-- Bodies: a plate 40 mm wide and 4 mm thick on the floor y = -4 mm, a disc of
-- radius 5 mm resting on it, moving down at v0.
local R, T = 5e-3, 4e-3
local plate = sim:body{ name = "plate", material = aluminium, dx = p.dx,
  shape = sph.rectangle{ min = { -20e-3, -T }, max = { 20e-3, 0 } } }
local disc = sim:body{ name = "disc", material = steel, dx = p.dx,
  shape = sph.disc{ center = { 0, R }, radius = R }, velocity = { 0, -p.v0 } }
sim:plane{ name = "floor", point = { 0, -T }, normal = { 0, 1 } }

-- A callback every 10 steps: the disc's kinetic energy and velocity, the force
-- between the bodies; the plate's starting shape, to measure the crater later.
local disc_mass = 0
local y0, ke0, peak_force = nil, nil, 0
sim:on_step{ every = 10, function(s)
  if not y0 then y0, disc_mass = s:values("y", plate), s:sum("m", disc) end
  local ke = s:kinetic_energy(disc)
  ke0 = ke0 or ke
  local force = s:contact_force(disc)[2]
  peak_force = math.max(peak_force, force)
  s:record("disc_ke_fraction", ke / ke0)
  s:record("disc_velocity", s:momentum(disc)[2] / disc_mass)
  s:record("contact_force", force)
  s:record("total_energy", s:total_energy())
end }

sim:run()

-- A report: metrics go to summary.json; print() talks to the user.
local final = sim:state()
local y = final:values("y", plate)
local crater = 0
for i = 1, #y do
  if y0[i] > -p.dx then crater = math.max(crater, y0[i] - y[i]) end  -- the top row
end
local _, e = sim:series("total_energy")
sim:report("rebound_velocity", final:momentum(disc)[2] / disc_mass)
sim:report("disc_ke_fraction", final:kinetic_energy(disc) / ke0)
sim:report("crater_depth_mm", crater * 1e3)
sim:report("plate_max_eps_p", final:max("eps_p", plate))
sim:report("peak_force_MN_per_m", peak_force / 1e6)
sim:report("energy_drift", math.abs(e[#e] / e[1] - 1))
print(string.format("crater %.3f mm, disc rebounds at %.1f m/s", crater * 1e3,
                    final:momentum(disc)[2] / disc_mass))
print("picture: tools/plot snapshot " .. sph.out_dir .. " --field eps_p --frames 4  ->  "
      .. sph.out_dir .. "/disc_on_plate_eps_p.png")
