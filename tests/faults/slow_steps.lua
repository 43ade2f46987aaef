-- A 1-D bar whose every step takes about `pause` seconds of wall time (a
-- busy on_step callback): long enough to send signals during a step, in the
-- build phase (`phase=build`: a top-level loop that never ends) or after the
-- run (`phase=after`).
local p = sph.params{ pause = 0.05, steps = 200, phase = "run", checkpoint = false }
if p.phase == "build" then
  while true do end
end
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, name = "slow", max_steps = p.steps, output = { every = 1e-7 } }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.01 / 40, velocity = { 10 } }
sim:on_step{ function(s)
  local t0 = os.clock()
  while os.clock() - t0 < p.pause do end
  s:record("ke", s:kinetic_energy())
end }
if p.checkpoint then sim:checkpoint{ every = 1 } end  -- never by time: only an interrupt writes one
sim:run()
sim:report("done", 1)
if p.phase == "after" then
  while true do end
end
