-- expect: 2
-- stderr: option 'output.fields': unknown or unavailable output field 'temperature'
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, max_steps = 3, output = { fields = { "x", "temperature" } } }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.001 }
sim:run()
