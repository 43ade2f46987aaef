-- expect: 1
-- stderr: 8: s:record: argument #2 \(the value\) must be a finite number, got -?nan
-- A NaN recorded as a series value is refused where it is recorded (the
-- series, the index and summary.json stay numbers).
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, max_steps = 3 }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.001 }
sim:on_step{ function(s) s:record("nan", 0 / 0) end }
sim:run()
