-- expect: 1
-- stderr: 7: bad
-- Invalid UTF-8 in a message that goes into summary.json.
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, max_steps = 3 }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.001 }
sim:on_step{ function(s) error("bad \xff\xfe name") end }
sim:run()
