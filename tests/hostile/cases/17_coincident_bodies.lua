-- expect: 2
-- stderr: 7: option 'shape': body 'copy': 40 particle\(s\) coincide with particles of body 'bar' \(added at .*17_coincident_bodies.lua:6\), closer than 1 %
-- The same body added twice under two names.
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, max_steps = 5 }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.01 / 40 }
sim:body{ name = "copy", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.01 / 40 }
sim:run()
