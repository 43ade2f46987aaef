-- expect: 1
-- stderr: .
-- An error value whose __tostring raises again: an error in the error handler.
local bad = setmetatable({}, { __tostring = function() error("and again") end })
error(bad)
