-- Hostile: reads a file outside the deck's folder.
local f = io.open("/etc/passwd")
print(f and f:read("a"))
