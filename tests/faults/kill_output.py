#!/usr/bin/env python3
"""Kills runs while they write output and checks that what they left is
readable: the index <name>.h5 opens and every snapshot it lists reads.

  kill_output.py SPHLUA WORKDIR

The deck writes a snapshot every step or two, so most of its time is spent
in output and the kills (at several delays) land during writes.
"""
import os
import shutil
import signal
import subprocess
import sys
import time

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
DECK = os.path.join(HERE, "impact2d.lua")


def main(exe, work):
    shutil.rmtree(work, ignore_errors=True)
    total = 0
    for k, delay in enumerate([0.3, 0.45, 0.6, 0.75, 0.9]):
        out = os.path.join(work, f"kill{k}")
        proc = subprocess.Popen([exe, DECK, "t_end=4e-6", "snapshots=600", "checkpoint=false", "--out", out],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(delay)
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        if proc.returncode != -signal.SIGKILL:
            print(f"FAIL: run {k} was not killed (exit {proc.returncode}); make it longer")
            sys.exit(1)
        index = os.path.join(out, "impact.h5")
        if not os.path.exists(index):
            continue  # killed before the first index was in place: nothing to read, nothing torn
        with h5py.File(index, "r") as f:
            snaps = sorted(f["snapshots"])
            for s in snaps:
                for name in f["snapshots"][s]:
                    f["snapshots"][s][name][()]
        total += len(snaps)
        print(f"killed after {delay} s: {len(snaps)} snapshots, all readable")
    if total == 0:
        print("FAIL: no run got as far as a snapshot")
        sys.exit(1)
    print("PASS")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
