-- expect: 5
-- args: --out {case}
-- stderr: cannot create output directory
-- The output directory named is a file.
sph.simulation{ dim = 1, max_steps = 1 }
