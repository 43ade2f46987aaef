#!/usr/bin/env python3
"""A full disk during output, simulated with a file-size limit (ulimit -f,
RLIMIT_FSIZE: works without root; SIGXFSZ is ignored so that write() fails
with EFBIG as it fails with ENOSPC on a full disk).

  disk_full.py SPHLUA WORKDIR

1. snapshots: the deck runs once unlimited to measure its files; then again
   with a limit between the size of a snapshot file and the final size of the
   growing index/series, so a write fails in the middle of the run.
2. a limit below the size of one snapshot file (HDF5's own write fails).
3. checkpoint: a limit below the size of one checkpoint.
Each must exit with code 5 naming the file, leave no temporary file, and
leave every snapshot the index lists readable (h5py).
"""
import os
import resource
import shutil
import signal
import subprocess
import sys

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
DECK = os.path.join(HERE, "impact2d.lua")


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def limited(limit_bytes):
    def pre():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))
    return pre


def check_output(out, r, what):
    print(f"{what}: exit {r.returncode}: {r.stderr.strip()}")
    if r.returncode != 5:
        fail(f"{what}: exit code {r.returncode}, expected 5")
    if "File too large" not in r.stderr:
        fail(f"{what}: the message does not say why (File too large)")
    temps = [os.path.join(d, f) for d, _, fs in os.walk(out) for f in fs if ".tmp." in f]
    if temps:
        fail(f"{what}: temporary files left: {temps}")
    with h5py.File(os.path.join(out, "impact.h5"), "r") as f:
        snaps = sorted(f["snapshots"])
        for s in snaps:
            for k in f["snapshots"][s]:
                f["snapshots"][s][k][()]
        n = len(f["series"]["contact_force"]["t"]) if "contact_force" in f["series"] else 0
    if not snaps and what != "disk full in a snapshot file":
        fail(f"{what}: no snapshot readable")
    print(f"{what}: {len(snaps)} snapshots and {n} series samples readable")


def main(exe, work):
    shutil.rmtree(work, ignore_errors=True)
    args = ["t_end=10e-6", "snapshots=40", "fields=x"]
    ref = os.path.join(work, "ref")
    r = subprocess.run([exe, DECK, *args, "checkpoint=false", "--out", ref], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"unlimited run: exit {r.returncode}: {r.stderr}")
    snap_dir = os.path.join(ref, "impact_snapshots")
    snap = max(os.path.getsize(os.path.join(snap_dir, f)) for f in os.listdir(snap_dir))
    grows = max(os.path.getsize(os.path.join(ref, f)) for f in ("impact.h5", "impact.xdmf"))
    print(f"snapshot file {snap} bytes, index files grow to {grows} bytes")
    if grows < snap + 8192:
        fail("the deck's index does not outgrow a snapshot: no limit separates them")
    out = os.path.join(work, "snapshots")
    r = subprocess.run([exe, DECK, *args, "checkpoint=false", "--out", out], capture_output=True, text=True,
                       preexec_fn=limited((snap + grows) // 2))
    check_output(out, r, "disk full during snapshots")

    # An HDF5 snapshot file itself hits the limit (the first one: the index
    # files are smaller than a snapshot at that point).
    out = os.path.join(work, "snapfile")
    r = subprocess.run([exe, DECK, *args, "checkpoint=false", "--out", out], capture_output=True, text=True,
                       preexec_fn=limited(snap // 2))
    check_output(out, r, "disk full in a snapshot file")
    if "impact_snapshots/000000.h5" not in r.stderr:
        fail("the message does not name the snapshot file")

    out = os.path.join(work, "checkpoint")
    r = subprocess.run([exe, DECK, *args, "--out", out], capture_output=True, text=True,
                       preexec_fn=limited(snap + 4096))
    check_output(out, r, "disk full during a checkpoint")
    if "checkpoint" not in r.stderr:
        fail("the message does not say the checkpoint failed")
    ckpts = os.path.join(out, "checkpoints")
    if os.path.isdir(ckpts) and os.listdir(ckpts):
        fail(f"a partial checkpoint is left: {os.listdir(ckpts)}")
    print("PASS")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
