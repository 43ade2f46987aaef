-- expect: 4
-- args: --sandbox-memory 16
-- stderr: the deck's Lua memory exceeded its bound of 16 MB
local t = {}
for i = 1, 1e9 do t[i] = string.rep("x", 100) .. i end
