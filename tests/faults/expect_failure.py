#!/usr/bin/env python3
"""Runs sphlua and checks how it fails.

  expect_failure.py CODE REGEX SPHLUA DECK [args...] --out DIR

Passes when the exit code is CODE, stderr matches REGEX, no temporary file is
left in DIR, and every snapshot DIR/<name>.h5 lists is readable (h5py). With
CODE 3 (numerical failure) the last snapshot must be the failing step's.
"""
import os
import re
import subprocess
import sys

import h5py


def main(argv):
    check(int(argv[1]), argv[2], argv[3:])
    print("PASS")


def check(code, regex, cmd):
    out = cmd[cmd.index("--out") + 1]
    r = subprocess.run(cmd, capture_output=True, text=True)
    print(r.stderr)
    if r.returncode != code:
        sys.exit(f"FAIL: exit code {r.returncode}, expected {code}")
    if not re.search(regex, r.stderr):
        sys.exit(f"FAIL: stderr does not match {regex!r}")
    temps = [os.path.join(d, f) for d, _, fs in os.walk(out) for f in fs if ".tmp." in f] if os.path.isdir(out) else []
    if temps:
        sys.exit(f"FAIL: temporary files left: {temps}")
    h5 = [f for f in os.listdir(out) if f.endswith(".h5")] if os.path.isdir(out) else []
    for name in h5:
        with h5py.File(os.path.join(out, name), "r") as f:
            snaps = sorted(f["snapshots"])
            for s in snaps:
                for k in f["snapshots"][s]:
                    f["snapshots"][s][k][()]
            print(f"{name}: {len(snaps)} snapshots readable")
            if code == 3:
                m = re.search(r"at step (\d+)", r.stderr)
                last = f["snapshots"][snaps[-1]].attrs["step"]
                if not m or int(m.group(1)) != last:
                    sys.exit(f"FAIL: the last snapshot is of step {last}, the failure at {m and m.group(1)}")
    if code == 3 and not h5:
        sys.exit("FAIL: no snapshot file for inspection")


if __name__ == "__main__":
    main(sys.argv)
