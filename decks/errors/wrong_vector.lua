-- A vector longer than the dimension (line 2).
local sim = sph.simulation{ dim = 2, t_end = 1e-3, gravity = { 0, -9.81, 0 } }
