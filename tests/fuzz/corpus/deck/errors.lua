local sim = sph.simulation{ dim = 1, t_end = 1, viscosity = { alpah = 1 } }
