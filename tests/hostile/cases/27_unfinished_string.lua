-- expect: 2
-- stderr: 27_unfinished_string.lua:3: unfinished string
local s = "never closed
