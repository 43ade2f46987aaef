-- An option only the engine can judge (an unknown output field): the error
-- must point at the sph.simulation call (line 5), not at sim:run (line 10).
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }

local sim = sph.simulation{ dim = 1, max_steps = 2,
  output = { fields = { "rho", "no_such_field" } },
}
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.001 }

sim:run()
