-- One 1-D aluminium rod (40 particles) for the stability-guard tests: each
-- `case` provokes one guard. Every case must stop with exit code 3, naming
-- the step, the particle, its body and the field, and leave a final snapshot.
local p = sph.params{ case = "none" }
local c = p.case
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
-- stiffening under compression (c grows as rho^3), so an impact shortens the time step
local water = sph.material{ name = "water", rho0 = 1000, eos = { kind = "tait", c0 = 100, gamma = 7 } }
local mat = al
local opts = { dim = 1, name = "rod", max_steps = 3000, output = { every = 1e-7 } }
local velocity = { 0 }
if c == "nan" then
  -- A converging flow one (fixed) step compresses by half into an EOS
  -- whose (rho/rho0)^2000 overflows: pressure, force and sound speed go Inf.
  mat = sph.material{ name = "stiff", rho0 = 1000, eos = { kind = "tait", c0 = 100, gamma = 2000 } }
  opts.dt = 1e-6
  velocity = function(x) return -5e5 * (x - 0.005) end
elseif c == "rho" then
  opts.dt = 1e-6                       -- far beyond CFL: the expansion empties particles in one step
  velocity = function(x) return 1e4 * (x - 0.005) end
elseif c == "dt" then
  opts.dt_collapse = 0.7               -- the impact on the wall below takes dt down to 0.63 of the first
  mat = water
  velocity = { -200 }
elseif c == "domain" then
  opts.domain = { min = { -0.001 }, max = { 0.0102 } }
  velocity = { 100 }
elseif c == "speed" then
  opts.max_speed = 50
  opts.gravity = { 1e9 }
elseif c == "speed_default" then
  opts.gravity = { 1e14 }              -- 100 x c0 = 5.1e5 m/s after a few steps
end
local sim = sph.simulation(opts)
sim:body{ name = "bar", material = mat, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.01 / 40, velocity = velocity }
if c == "dt" then sim:plane{ name = "wall", point = { 0 }, normal = { 1 } } end
sim:run()
