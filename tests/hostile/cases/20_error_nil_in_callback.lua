-- expect: 1
-- stderr: 20_error_nil_in_callback.lua:7: \(error object is a nil value\)
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, max_steps = 20 }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.001 }
sim:on_step{ function(s)
  if s.step == 3 then error(nil) end
end }
sim:run()
