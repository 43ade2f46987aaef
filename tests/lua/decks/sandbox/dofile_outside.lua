-- Hostile: runs Lua code from outside the deck's folder.
dofile("decks/rods.lua")
