#!/usr/bin/env python3
"""SIGINT and SIGTERM, sent for real to the sphlua executable.

  interrupt.py SPHLUA WORKDIR

1. SIGINT during a run that checkpoints (tests/faults/impact2d.lua): exit 6,
   "interrupted by SIGINT" with the checkpoint to restart from; summary.json
   says "interrupted" with the step reached; a checkpoint and the last
   snapshot are of that step; the run continued from that checkpoint reaches
   t_end and lists each snapshot once.
2. SIGTERM during a run without checkpoints (slow_steps.lua): exit 6, the
   final snapshot of the stopping step, the series, the summary.
3. A second signal during the graceful stop ends the process at once (it
   dies of the signal); what is on disk stays readable, and summary.json
   says "running" (the run recorded no end), not an earlier run's status.
4. SIGINT in the deck's build phase (a Lua loop), and after its run: exit 6
   within a second, naming the deck line.
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def start(exe, deck, out, *extra):
    return subprocess.Popen([exe, os.path.join(HERE, deck), "--out", out, *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def wait_for(cond, proc, what, timeout=60):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if cond():
            return
        if proc.poll() is not None:
            fail(f"the run ended before {what}: {proc.communicate()}")
        time.sleep(0.005)
    proc.kill()
    fail(f"timed out waiting for {what}")


def summary(out):
    try:
        with open(os.path.join(out, "summary.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def snapshots(out, name):
    with h5py.File(os.path.join(out, name + ".h5"), "r") as f:
        snaps = sorted(f["snapshots"])
        return [(int(f["snapshots"][s].attrs["step"]), float(f["snapshots"][s].attrs["time"])) for s in snaps]


def finish(proc, timeout=30):
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        fail("the interrupted run did not stop")
    return proc.returncode, out, err


def checkpoints(out):
    d = os.path.join(out, "checkpoints")
    return sorted(f for f in os.listdir(d) if f.endswith(".ckpt")) if os.path.isdir(d) else []


def main(exe, work):
    shutil.rmtree(work, ignore_errors=True)  # an earlier run's checkpoints would be waited for
    os.makedirs(work)

    # 1. SIGINT, with checkpoints, then --restart from the one it wrote.
    out = os.path.join(work, "sigint")
    short = ["t_end=4e-6", "every=4e-7", "snapshots=4", "keep=100"]  # a fifth of the deck's run: cheap
    proc = start(exe, "impact2d.lua", out, *short)
    wait_for(lambda: len(checkpoints(out)) >= 2, proc, "two checkpoints")
    t_sent = time.time()
    proc.send_signal(signal.SIGINT)
    code, _, err = finish(proc)
    print(f"SIGINT: exit {code} after {time.time() - t_sent:.2f} s: {err.strip().splitlines()[-1]}")
    if code != 6:
        fail(f"exit {code}, expected 6: {err}")
    if "interrupted by SIGINT at step" not in err or "continue with --restart" not in err:
        fail(f"stderr does not say how it stopped: {err}")
    s = summary(out)
    if s.get("status") != "interrupted" or s.get("stop_reason") != "interrupted":
        fail(f"summary: {s.get('status')}, {s.get('stop_reason')}")
    step = s["steps"]
    ckpt = os.path.join(out, "checkpoints", f"impact_{step:09d}.ckpt")
    if not os.path.exists(ckpt) or ckpt not in err:
        fail(f"no checkpoint of the stopping step {step}: {checkpoints(out)}")
    snaps = snapshots(out, "impact")
    if snaps[-1][0] != step:
        fail(f"the last snapshot is of step {snaps[-1][0]}, the run stopped at {step}")
    r = subprocess.run([exe, os.path.join(HERE, "impact2d.lua"), "--out", out, "--restart", ckpt, *short],
                       capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"restart from the interrupt's checkpoint: exit {r.returncode}: {r.stderr}")
    s = summary(out)
    if s.get("status") != "ok" or s.get("stop_reason") != "t_end" or s.get("restarted_from_step") != step:
        fail(f"restarted summary: {s.get('status')}, {s.get('stop_reason')}, {s.get('restarted_from_step')}")
    times = [t for _, t in snapshots(out, "impact")]
    if times != sorted(set(times)):
        fail(f"the continued index repeats or reorders snapshots: {times}")
    print(f"restarted from step {step}: {len(times)} snapshots, to t = {s['t_final']}")

    # 2. SIGTERM, no checkpoints.
    out = os.path.join(work, "sigterm")
    proc = start(exe, "slow_steps.lua", out)
    snap_dir = os.path.join(out, "slow_snapshots")
    wait_for(lambda: os.path.isdir(snap_dir) and len([f for f in os.listdir(snap_dir) if f.endswith(".h5")]) >= 2,
             proc, "the second snapshot")  # some steps into the run
    proc.send_signal(signal.SIGTERM)
    code, _, err = finish(proc)
    if code != 6 or "interrupted by SIGTERM" not in err or "the deck writes no checkpoints" not in err:
        fail(f"SIGTERM: exit {code}: {err}")
    s = summary(out)
    snaps = snapshots(out, "slow")
    if s.get("status") != "interrupted" or snaps[-1][0] != s["steps"] or not 0 < s["steps"] < 200 or checkpoints(out):
        fail(f"SIGTERM: summary {s.get('status')} at {s.get('steps')}, last snapshot {snaps[-1]}")
    if "done" in s.get("metrics", {}):
        fail("the deck went on after the interrupted run")
    print(f"SIGTERM: exit 6 at step {s['steps']}, final snapshot written, no checkpoint")

    # 3. A second signal during the stop: at once, by the signal.
    out = os.path.join(work, "twice")
    proc = start(exe, "slow_steps.lua", out, "pause=0.3", "checkpoint=true")
    wait_for(lambda: summary(out).get("status") == "running" and os.path.exists(os.path.join(out, "slow.h5")),
             proc, "the run")
    time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    time.sleep(0.05)  # inside the step's 0.3 s callback
    proc.send_signal(signal.SIGINT)
    code, _, err = finish(proc, timeout=5)
    if code != -signal.SIGINT:
        fail(f"second SIGINT: exit {code}, expected death by SIGINT: {err}")
    snapshots(out, "slow")  # readable
    if summary(out).get("status") != "running":  # the start marker: no end was recorded
        fail(f"after death by SIGINT the summary says {summary(out).get('status')!r}, not 'running'")
    print("second SIGINT: died of SIGINT, output readable, summary still 'running'")

    # 4. Outside a run: the build phase, and after the run.
    for phase, words in (("build", "slow_steps.lua:7: interrupted by SIGINT"), ("after", "slow_steps.lua:21: interrupted by SIGINT")):
        out = os.path.join(work, "phase_" + phase)
        proc = start(exe, "slow_steps.lua", out, "phase=" + phase, "pause=0", "steps=3")
        if phase == "after":  # the run's end writes the series CSV; then the deck loops
            wait_for(lambda: os.path.exists(os.path.join(out, "slow_series.csv")), proc, "the end of the run")
        time.sleep(0.3)
        t_sent = time.time()
        proc.send_signal(signal.SIGINT)
        code, _, err = finish(proc, timeout=5)
        took = time.time() - t_sent
        if code != 6 or words not in err or took > 2:
            fail(f"SIGINT in phase {phase}: exit {code} after {took:.2f} s: {err}")
        s = summary(out)
        if phase == "build" and s:
            fail("a summary for a deck that never ran")
        if phase == "after" and (s.get("status") != "interrupted" or s.get("steps") != 3 or s["metrics"].get("done") != 1):
            fail(f"after the run: summary {s}")
        print(f"SIGINT in phase {phase}: exit 6 after {took:.2f} s")
    print("PASS")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
