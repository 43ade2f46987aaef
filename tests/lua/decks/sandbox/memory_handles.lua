-- Hostile: fills memory with handles, so that the bound is hit while the
-- binding's C++ code is allocating (a memory error there would longjmp over
-- its destructors: the ASan build's leak check sees that).
local t = {}
while true do t[#t + 1] = sph.segment{ from = 0, to = #t + 1 } end
