-- Hostile: loads a binary chunk (hand-made bytecode can break out of the VM).
-- Text-mode load refuses a binary chunk quietly ...
local f, err = load("\27LuaT\0\25\147\r\n\26\n\4\8\8", "=bytes")
assert(f == nil and err:find("binary chunk"), "a binary chunk was loaded in text mode")
-- ... and asking for mode "b" stops the deck.
load("\27LuaT\0\25\147\r\n\26\n\4\8\8", "=bytes", "b")
