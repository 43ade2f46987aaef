-- expect: 2
-- stderr: 5: the sandbox marker comes after the deck's first line of code
-- A marker after code would take effect too late: refused, not ignored.
local x = 1
-- sphlua: sandbox
os.execute("true")
