-- expect: 2
-- stderr: :[0-9]+: option .velocity.: body 'bar': the initial velocity of particle 0, \(1e\+300, 0, 0\) m/s, is not physical
-- v0 = 1e300: its square overflows (it used to stop saying nothing limits the time step).
local p = sph.params{ v0 = 1e300 }
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, t_end = 1e-5 }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.01 / 40,
          velocity = { p.v0 } }
sim:run()
