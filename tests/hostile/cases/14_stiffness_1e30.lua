-- expect: 3
-- stderr: projected cost at step 0
-- stderr: the sound speed c = 1.92e\+13 m/s of particle 0 of body 'bar' \(material 'diamondish'
-- stderr: check the EOS parameters of material 'diamondish'
-- stderr: sph.simulation\{ max_projected_steps = N \}
-- K = 1e30 Pa: dt = 4e-18 s, 2.6e12 steps to t_end (it used to run for 350,000 hours).
local m = sph.material{ name = "diamondish", rho0 = 2700, eos = { kind = "linear", K = 1e30 } }
local sim = sph.simulation{ dim = 1, t_end = 1e-5 }
sim:body{ name = "bar", material = m, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.01 / 40 }
sim:run()
