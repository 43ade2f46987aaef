#!/usr/bin/env python3
"""End-to-end checkpoint/restart through the executable.

  kill_restart.py SPHLUA WORKDIR

1. Runs tests/faults/impact2d.lua to the end (reference).
2. Runs it again, SIGKILLs it once a checkpoint half-way exists, checks that
   the output left behind is readable (every listed snapshot opens), restarts
   it from its newest checkpoint and compares with the reference BITWISE:
   every metric of summary.json (from the deck's Lua locals saved through
   save/restore and from the final state), the step count, every snapshot
   (times and every dataset) and every recorded series.
3. Refusals, each exit code 2 with its message: other parameters, another
   deck, a damaged and a truncated checkpoint.
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
DECK = os.path.join(HERE, "impact2d.lua")


def run(exe, out, *extra, deck=DECK):
    return subprocess.run([exe, deck, "--out", out, *extra], capture_output=True, text=True)


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def checkpoints(out):
    d = os.path.join(out, "checkpoints")
    if not os.path.isdir(d):
        return []
    return sorted(f for f in os.listdir(d) if f.endswith(".ckpt"))


def read_all(out):
    """Every snapshot and series of <out>/impact.h5, as numpy arrays."""
    snaps, series = {}, {}
    with h5py.File(os.path.join(out, "impact.h5"), "r") as f:
        for name in f["snapshots"]:
            g = f["snapshots"][name]
            snaps[name] = {"time": g.attrs["time"], "step": g.attrs["step"],
                           **{k: np.array(g[k]) for k in g}}
        for name in f["series"]:
            series[name] = (np.array(f["series"][name]["t"]), np.array(f["series"][name]["value"]))
    return snaps, series


def same_arrays(a, b):
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


def main(exe, work):
    shutil.rmtree(work, ignore_errors=True)
    ref, cut = os.path.join(work, "ref"), os.path.join(work, "cut")

    r = run(exe, ref)
    if r.returncode != 0:
        fail(f"reference run exited {r.returncode}: {r.stderr}")
    ref_summary = json.load(open(os.path.join(ref, "summary.json")))
    n_ref = ref_summary["steps"]

    # Killed run: SIGKILL as soon as a checkpoint past 40 % of the run exists.
    proc = subprocess.Popen([exe, DECK, "--out", cut], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline:
        steps = [int(f.split("_")[-1].split(".")[0]) for f in checkpoints(cut)]
        if steps and max(steps) >= 0.4 * n_ref:
            break
        if proc.poll() is not None:
            fail("the run ended before it could be killed")
        time.sleep(0.005)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    if proc.returncode != -signal.SIGKILL:
        fail(f"expected the run to die of SIGKILL, got {proc.returncode}")
    left = checkpoints(cut)
    if not left:
        fail("no checkpoint left")
    # keep = 3; a kill between writing a new checkpoint and pruning the
    # oldest (the order that never leaves fewer than `keep`) leaves one more.
    if len(left) > 4:
        fail(f"keep = 3 but {len(left)} checkpoints remain: {left}")
    # What the killed run left is readable.
    snaps, _ = read_all(cut)
    if not snaps:
        fail("the killed run left no readable snapshot")
    newest = os.path.join(work, "saved.ckpt")  # the restarted run prunes its own copy (keep = 3)
    shutil.copy(os.path.join(cut, "checkpoints", left[-1]), newest)
    print(f"killed after {left[-1]}, {len(snaps)} snapshots readable")

    r = run(exe, cut, "--restart", newest)
    if r.returncode != 0:
        fail(f"restart exited {r.returncode}: {r.stderr}")
    summary = json.load(open(os.path.join(cut, "summary.json")))
    if summary["steps"] != n_ref or summary["t_final"] != ref_summary["t_final"]:
        fail(f"steps/t_final {summary['steps']}/{summary['t_final']} vs {n_ref}/{ref_summary['t_final']}")
    for k, v in ref_summary["metrics"].items():
        if summary["metrics"].get(k) != v:
            fail(f"metric {k}: restarted {summary['metrics'].get(k)!r}, uninterrupted {v!r}")
    a_snaps, a_series = read_all(ref)
    b_snaps, b_series = read_all(cut)
    if sorted(a_snaps) != sorted(b_snaps):
        fail(f"snapshots differ: {sorted(a_snaps)} vs {sorted(b_snaps)}")
    for name, a in a_snaps.items():
        b = b_snaps[name]
        if a["time"] != b["time"] or a["step"] != b["step"] or sorted(a) != sorted(b):
            fail(f"snapshot {name}: time/step/fields differ")
        for k, v in a.items():
            if isinstance(v, np.ndarray) and not same_arrays(v, b[k]):
                fail(f"snapshot {name} field {k} differs")
    if sorted(a_series) != sorted(b_series):
        fail("series names differ")
    for k, (t, v) in a_series.items():
        if not (same_arrays(t, b_series[k][0]) and same_arrays(v, b_series[k][1])):
            fail(f"series {k} differs")
    leftovers = [f for f in os.listdir(os.path.join(cut, "impact_snapshots")) if not f.endswith(".h5")]
    if leftovers:
        fail(f"temporary files left behind: {leftovers}")
    print(f"restart bitwise equal: {len(a_snaps)} snapshots, {len(a_series)} series, "
          f"{len(ref_summary['metrics'])} metrics, {n_ref} steps")

    # Refusals (exit 2, nothing run).
    def refused(what, words, *extra, deck=DECK, ckpt=newest):
        r = run(exe, os.path.join(work, "refused"), "--restart", ckpt, *extra, deck=deck)
        if r.returncode != 2 or words not in r.stderr:
            fail(f"{what}: exit {r.returncode}, stderr {r.stderr!r} (expected 2 and {words!r})")
        print(f"refused {what}: {r.stderr.strip().splitlines()[0]}")

    refused("other parameters", "v0 = 150 (here 151)", "v0=151")
    other = os.path.join(work, "other.lua")
    with open(other, "w") as f:
        f.write(open(DECK).read().replace("yield = 0.4e9", "yield = 0.5e9"))
    refused("another deck", "another deck", deck=other)
    data = open(newest, "rb").read()
    damaged = os.path.join(work, "damaged.ckpt")
    with open(damaged, "wb") as f:
        f.write(data[:100] + bytes([data[100] ^ 1]) + data[101:])
    refused("a damaged checkpoint", "checksum", ckpt=damaged)
    with open(damaged, "wb") as f:
        f.write(data[: len(data) * 2 // 3])
    refused("a truncated checkpoint", "truncated", ckpt=damaged)
    with open(damaged, "wb") as f:
        f.write(b"")
    refused("an empty file", "not a sphlua checkpoint", ckpt=damaged)

    # Checkpoints by wall time.
    wall = os.path.join(work, "wall")
    r = run(exe, wall, "t_end=10e-6", "every=0", "every_wall=0.05", "keep=100")
    if r.returncode != 0 or not checkpoints(wall):
        fail(f"every_wall: exit {r.returncode}, checkpoints {checkpoints(wall)}")
    print(f"every_wall = 0.05 s: {len(checkpoints(wall))} checkpoints")
    print("PASS")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
