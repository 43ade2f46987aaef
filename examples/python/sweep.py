#!/usr/bin/python3
"""The rods sweep from Python: sphlua.run() runs a deck in process and
returns its metrics, its summary, the series its callbacks recorded and the
final fields as numpy arrays.

  PYTHONPATH=<prefix>/lib/python3.11/dist-packages python3 examples/python/sweep.py [DECK] [name=value ...]
"""
import sys

import numpy as np
import sphlua

deck, fixed = "decks/rods.lua", {}
for a in sys.argv[1:]:
    if "=" in a:
        name, value = a.split("=", 1)
        try:
            fixed[name] = int(value)
        except ValueError:
            fixed[name] = float(value)
    else:
        deck = a

print(f"sphlua {sphlua.__version__}, {deck}")
previous = 2.0
for alpha in (0.4, 0.8, 1.2, 1.6, 2.0):
    r = sphlua.run(deck, params={**fixed, "alpha": alpha})
    recovery = r["metrics"]["ke_recovery"]
    ke = r["series"]["ke"]
    x, vx = r["fields"]["x"], r["fields"]["vx"]
    left = x < 0  # the left rod, moving back to the left after the impact
    print(f"alpha {alpha:.1f}: ke_recovery {recovery:.6f} after {r['summary']['steps']} steps, "
          f"left rod at {vx[left].mean():.3f} m/s, status {r['summary']['status']}")
    assert isinstance(vx, np.ndarray) and vx.shape == x.shape
    assert 0 < recovery <= 1 and recovery < previous, "the recovery falls as alpha grows"
    assert abs(ke["v"][-1] / ke["v"][0] - recovery) < 1e-12
    previous = recovery

# A deck's errors are Python exceptions carrying the deck's file:line.
try:
    sphlua.run(deck, params={"alpah": 1})
except sphlua.DeckOptionError as e:
    print(f"a typo is caught: {e}")
else:
    sys.exit("the typo was not caught")
