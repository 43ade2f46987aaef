-- Hostile: makes bytecode to patch and load.
local code = string.dump(function() return 1 end)
