-- expect: 2
-- args: =3
-- stderr: '=3' is not a parameter override; write name=value
local p = sph.params{ v0 = 1 }
