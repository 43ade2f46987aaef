-- expect: 4
-- args: --sandbox
-- stderr: module 'passwd' not found: the sandbox loads Lua modules from the deck's folder only
assert(type(package.path) == "string")
package.path = "/etc/?;" .. package.path
require("passwd")
