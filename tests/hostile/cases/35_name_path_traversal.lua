-- expect: 2
-- stderr: option 'name' '../../etc/passwd' names the output files
sph.simulation{ dim = 1, max_steps = 3, name = "../../etc/passwd" }
