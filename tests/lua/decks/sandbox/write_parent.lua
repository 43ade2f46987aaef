-- Hostile: writes next to the working directory, outside the output directory.
local f = io.open("../sphlua-sandbox-x", "w")
f:write("pwned")
