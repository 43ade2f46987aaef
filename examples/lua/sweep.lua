-- The rods sweep from Debian's stock Lua interpreter: require "sphlua" gives
-- the deck API (the same `sph` table a deck sees), and sph.run_deck runs a
-- deck in a Lua state of its own and returns what it reported.
--
--   LUA_CPATH='<prefix>/lib/lua/5.4/?.so;;' lua5.4 examples/lua/sweep.lua [DECK] [name=value ...]
local sph = require "sphlua"

local deck, fixed = "decks/rods.lua", {}
for _, a in ipairs(arg) do
  local name, value = a:match("^([%w_]+)=(.*)$")
  if name then fixed[name] = tonumber(value) or value else deck = a end
end

print(string.format("sphlua %s, %s", sph.version, deck))
local previous = 2
for k = 1, 5 do
  local params = { alpha = 0.4 * k }
  for name, value in pairs(fixed) do params[name] = value end
  local r = sph.run_deck(deck, params)
  local recovery = r.metrics.ke_recovery
  print(string.format("alpha %.1f: ke_recovery %.6f after %d steps (%d points of the ke series)",
                      params.alpha, recovery, r.stats.steps, #r.series.ke.v))
  assert(recovery > 0 and recovery <= 1 and recovery < previous, "the recovery falls as alpha grows")
  previous = recovery
end

-- A deck's errors are Lua errors carrying the deck's file:line.
local ok, message = pcall(sph.run_deck, deck, { alpah = 1 })
assert(not ok and message:find("unknown parameter 'alpah'"), message)
print("a typo is caught: " .. message)
