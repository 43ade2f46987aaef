-- sphlua: sandbox off
-- expect: 2
-- stderr: 22_marker_sandbox_off.lua:1: this line reads as a sandbox marker but is not one
os.execute("true")
