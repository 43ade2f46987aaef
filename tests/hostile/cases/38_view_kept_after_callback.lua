-- expect: 1
-- stderr: 9: .*this step view belongs to a callback that has returned
-- A step view kept past its callback is refused, not read from freed state.
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, max_steps = 3 }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.001 }
local kept
sim:on_step{ function(s) kept = s end }
sim:run() print(kept:kinetic_energy())
