-- An unknown enumeration value (line 2).
local sim = sph.simulation{ dim = 2, t_end = 1e-3, contact = "glue" }
