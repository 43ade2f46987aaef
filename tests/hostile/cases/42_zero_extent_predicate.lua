-- expect: 2
-- stderr: sph.predicate: option 'max' must exceed 'min'
local s = sph.predicate{ min = { 0, 0 }, max = { 1, 0 }, inside = function() return true end }
