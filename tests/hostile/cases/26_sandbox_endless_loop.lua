-- expect: 4
-- args: --sandbox-instructions 1e6
-- stderr: exceeded its bound of 1000000 Lua instructions \(raise it with --sandbox-instructions N\)
while true do end
