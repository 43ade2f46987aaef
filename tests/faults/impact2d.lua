-- A small 2-D impact for the checkpoint/restart and output-fault tests: a
-- steel disc onto a steel plate lying on a rigid floor, plastic, with AV and
-- compression-only contact. Long enough (a few seconds) to be killed mid-way.
-- The deck keeps diagnostics in Lua locals (peak force, first and last
-- contact, a table of samples) and saves them with each checkpoint.
local p = sph.params{ v0 = 150, dx = 0.25e-3, t_end = 20e-6, snapshots = 10, every = 1e-6,
                      every_wall = 0, keep = 3, fields = "default", checkpoint = true }

local steel = sph.material{ name = "steel", rho0 = 7850, eos = { kind = "linear", K = 160e9 },
                            strength = { kind = "von-mises", mu = 80e9, yield = 0.4e9 } }

local sim = sph.simulation{
  dim = 2, name = "impact", t_end = p.t_end,
  viscosity = { alpha = 1, beta = 1 },
  output = { every = p.t_end / p.snapshots, fields = p.fields == "x" and { "x" } or nil },
}
local plate = sim:body{ name = "plate", material = steel, dx = p.dx,
                        shape = sph.rectangle{ min = { -5e-3, 0.5 * p.dx }, max = { 5e-3, 3e-3 } } }
local disc = sim:body{ name = "disc", material = steel, dx = p.dx,
                       shape = sph.disc{ center = { 0, 5.25e-3 }, radius = 2e-3 }, velocity = { 0, -p.v0 } }
sim:plane{ name = "floor", point = { 0, 0 }, normal = { 0, 1 } }

local peak_force, first_contact, last_contact = 0, -1, -1
local samples = { n = 0, ke = {}, label = "ke every 20 steps", still_going = true }
sim:on_step{ every = 1, function(s)
  local f = math.abs(s:contact_force(disc)[2])
  s:record("contact_force", f)
  if f > peak_force then peak_force = f end
  if f > 0 then
    if first_contact < 0 then first_contact = s.time end
    last_contact = s.time
  end
  if s.step % 20 == 0 then
    samples.n = samples.n + 1
    samples.ke[samples.n] = s:kinetic_energy()
  end
end }

if p.checkpoint then sim:checkpoint{
  every = p.every > 0 and p.every or nil, every_wall = p.every_wall > 0 and p.every_wall or nil, keep = p.keep,
  save = function() return { peak_force = peak_force, first = first_contact, last = last_contact, samples = samples } end,
  restore = function(t)
    peak_force, first_contact, last_contact, samples = t.peak_force, t.first, t.last, t.samples
  end,
} end

local stats = sim:run()
local s = sim:state()
local ke_sum = 0
for i = 1, samples.n do ke_sum = ke_sum + samples.ke[i] end
sim:report("peak_force", peak_force)
sim:report("first_contact", first_contact)
sim:report("last_contact", last_contact)
sim:report("samples", samples.n)
sim:report("ke_sample_sum", ke_sum)
sim:report("ke_final", s:kinetic_energy())
sim:report("plate_top_min_y", s:min("y", plate))
sim:report("disc_vy", s:momentum(disc)[2] / (s:count(disc) * 7850 * p.dx ^ 2))
sim:report("steps", stats.steps)
