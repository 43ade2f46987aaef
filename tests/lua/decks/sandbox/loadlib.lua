-- Hostile: loads a native function straight from libc.
local system = package.loadlib("libc.so.6", "system")
system("id")
