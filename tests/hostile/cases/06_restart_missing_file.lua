-- expect: 2
-- args: --restart /nonexistent/run_000000010.ckpt
-- stderr: is not a checkpoint file
sph.simulation{ dim = 1, max_steps = 1 }
