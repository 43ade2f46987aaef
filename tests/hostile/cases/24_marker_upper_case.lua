-- SPHLUA: SANDBOX
-- expect: 4
-- stderr: 5: sandbox: os.execute is not allowed
-- A marker in capitals asks for the sandbox too.
os.execute("true")
