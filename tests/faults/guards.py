#!/usr/bin/env python3
"""Each stability guard provoked by one case of rod.lua (one process, so
h5py is imported once): exit code 3, a diagnosis naming step, particle,
body and field, and a readable last snapshot of the failing step.

  guards.py SPHLUA WORKDIR
"""
import os
import sys

from expect_failure import check

HERE = os.path.dirname(os.path.abspath(__file__))
CASES = {
    "nan": r"at step 1, .*particle [0-9]+ of body 'bar': field 'v' is not finite.*x = \(",
    "rho": r"at step 3, .*particle 12 of body 'bar': field 'rho' is not positive",
    "dt": r"time step collapsed at step [0-9]+.*< 0.7 x the first dt.*particle 0 of body 'bar'",
    "domain": r"particle 39 of body 'bar': field 'x' left the domain \[\(-0.001\), \(0.0102\)\]",
    "speed": r"particle 0 of body 'bar': field 'v': speed 52.* exceeds max_speed = 50;",
    "speed_default": r"field 'v': speed .* exceeds max_speed = 509175 \(the default",
}

if __name__ == "__main__":
    exe, work = sys.argv[1], sys.argv[2]
    for case, regex in CASES.items():
        print(f"== {case}")
        check(3, regex, [exe, os.path.join(HERE, "rod.lua"), f"case={case}", "--out", os.path.join(work, case)])
    print("PASS")
