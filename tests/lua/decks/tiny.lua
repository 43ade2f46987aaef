-- Two 1-D bars meeting at x = 0.01: small and fast, for the Lua-layer tests.
local p = sph.params{ v0 = 10, n = 10, steps = 10, correction = "off", av = true, tag = "base" }

local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }

local sim = sph.simulation{
  dim = 1, name = "tiny", max_steps = p.steps,
  viscosity = p.av and { alpha = 1, beta = 1 } or false,
  correction = p.correction,
}
local dx = 0.01 / p.n
local left = sim:body{ name = "left", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = dx,
                       velocity = { p.v0 } }
sim:body{ name = "right", material = al, shape = sph.segment{ from = 0.01, to = 0.02 }, dx = dx,
          velocity = function(x) return -p.v0 end }

sim:on_step{ every = 2, function(s)
  s:record("ke_left", s:kinetic_energy(left))
  s:record("rho_max", s:max("rho", { body = "right", first = 1, count = 3 }))
end }

local stats = sim:run()
local t, ke = sim:series("ke_left")
sim:report("series_length", #t)
sim:report("ke_left_first", ke[1])
sim:report("steps", stats.steps)
sim:report("particles", sim:state():count())
sim:report("v0", p.v0)
