-- expect: 1
-- stderr: 9: sim:run: cannot start inside a callback of simulation .outer., which is running
-- A callback that runs another simulation inside the running one.
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local inner = sph.simulation{ dim = 1, name = "inner", max_steps = 2 }
inner:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.001 }
local outer = sph.simulation{ dim = 1, name = "outer", max_steps = 3 }
outer:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.001 }
outer:on_step{ function(s) inner:run() end }
outer:run()
