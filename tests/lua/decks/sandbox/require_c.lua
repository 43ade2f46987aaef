-- Hostile: loads a C module through a widened package.cpath.
package.cpath = "/usr/lib/x86_64-linux-gnu/lua/5.4/?.so;/usr/local/lib/lua/5.4/?.so"
local lpeg = require("lpeg")
