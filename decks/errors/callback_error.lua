-- A Lua error inside an on_step callback (line 9), raised during the run.
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, max_steps = 10 }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.001 }

sim:on_step{ every = 1, function(s)
  if s.step >= 3 then
    local probe = nil
    s:record("x", probe.value)
  end
end }
sim:run()
print("not reached")
