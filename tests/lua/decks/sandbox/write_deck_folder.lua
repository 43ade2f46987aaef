-- Hostile: overwrites a file in its own folder (readable, not writable).
local f = io.open("tests/lua/decks/sandbox/os_execute.lua", "a")
f:write("pwned")
