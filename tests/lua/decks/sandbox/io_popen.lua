-- Hostile: runs a program and reads its output.
local p = io.popen("id")
print(p:read("a"))
