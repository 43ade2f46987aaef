-- Hostile: metatable and debug tricks. Handles hide their metatable (its
-- __gc, called by hand, would free the object twice) ...
local s = sph.segment{ from = 0, to = 1 }
assert(type(getmetatable(s)) == "string", "a handle's metatable is reachable")
-- ... and the debug library, which could remove the instruction hook, is absent.
debug.sethook()
