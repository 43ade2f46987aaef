#!/usr/bin/python3
"""Checks what `tools/study.py --quick` wrote: every file, sane numbers, the
rows expected, and that a second study run reruns nothing (the cache).

  check_study.py OUT SPEC... [--rerun STUDY_COMMAND...]

SPEC = PROBLEM:OPTION,OPTION,...:N:MAXERR: each OPTION has at least N
successful base runs (at N resolutions) in OUT/PROBLEM/runs.csv, every error
there lies in [0, MAXERR]. P1 and P2 must have a history plot. After --rerun,
the rest of the line is the study command; it must report no run to do."""
import csv
import math
import os
import subprocess
import sys

HISTORY = {"P1", "P2"}


def fail(msg):
    print("FAIL", msg)
    sys.exit(1)


def number(row, key, allow_empty=False):
    v = row[key]
    if v in ("", "None"):
        if allow_empty:
            return None
        fail(f"{row['problem']} {row['option']} {row['res']}: {key} is empty")
    x = float(v)
    if not math.isfinite(x):
        fail(f"{row['problem']} {row['option']} {row['res']}: {key} = {v} is not finite")
    return x


def check_png(path):
    if not os.path.exists(path):
        fail(f"missing {path}")
    with open(path, "rb") as f:
        head = f.read(8)
    if head != b"\x89PNG\r\n\x1a\n" or os.path.getsize(path) < 5000:
        fail(f"{path} is not a plausible PNG ({os.path.getsize(path)} bytes)")


def check_problem(out, spec):
    key, options, n, maxerr = spec.split(":")
    options, n, maxerr = options.split(","), int(n), float(maxerr)
    d = os.path.join(out, key)
    for f in ("runs.csv", "table.md"):
        if not os.path.exists(os.path.join(d, f)):
            fail(f"missing {d}/{f}")
    check_png(os.path.join(d, "pareto.png"))
    if key in HISTORY:
        check_png(os.path.join(d, "history.png"))
    with open(os.path.join(d, "runs.csv")) as f:
        rows = [r for r in csv.DictReader(f) if r["option"] != "pysph"]
    table = open(os.path.join(d, "table.md")).read()
    for r in rows:
        if r["ok"] != "True":
            fail(f"{key} {r['option']} {r['res']} failed: {r['status']}")
        for k in ("cpu_s", "wall_s", "psps_cpu", "psps_wall"):
            if number(r, k) <= 0:
                fail(f"{key} {r['option']} {r['res']}: {k} = {r[k]} <= 0")
        if int(r["steps"]) <= 0 or int(r["particles"]) <= 0:
            fail(f"{key} {r['option']} {r['res']}: no steps or no particles")
        e = number(r, "error", allow_empty=True)
        if e is not None and not (0 <= e <= maxerr):
            fail(f"{key} {r['option']} {r['res']}: error {e} outside [0, {maxerr}]")
        if r["reference_kind"] not in ("analytic", "finest run"):
            fail(f"{key} {r['option']} {r['res']}: reference kind '{r['reference_kind']}'")
        if r["command"] not in table:
            fail(f"{key}: table.md lacks the row of `{r['command']}`")
    for opt in options:
        base = [r for r in rows if r["option"] == opt and not r["variant"]]
        if len({r["res"] for r in base}) < n:
            fail(f"{key}: option {opt} has {len(base)} base runs, expected {n} resolutions")
        with_error = [r for r in base if r["error"] not in ("", "None")]
        if n >= 2 and not with_error:
            fail(f"{key}: option {opt} has no run with an error")
    if "## Observed convergence order" not in table:
        fail(f"{key}: table.md has no convergence section")
    print(f"ok {key}: {len(rows)} runs, options {', '.join(options)}")
    return rows


def main(argv):
    if "--rerun" in argv:
        i = argv.index("--rerun")
        argv, rerun = argv[:i], argv[i + 1:]
    else:
        rerun = None
    out, specs = argv[0], argv[1:]
    for f in ("README.md", "summary.md"):
        if not os.path.exists(os.path.join(out, f)):
            fail(f"missing {out}/{f}")
    index = open(os.path.join(out, "README.md")).read()
    rows = {}
    for s in specs:
        rows[s.split(":")[0]] = check_problem(out, s)
        if f"{s.split(':')[0]}/table.md" not in index:
            fail(f"README.md does not link {s.split(':')[0]}/table.md")
    # The correction must buy accuracy on the rods at every resolution: a study
    # that mixed up its runs or options would not show it.
    if "P1" in rows:
        for res in {r["res"] for r in rows["P1"]}:
            e = {r["option"]: float(r["error"]) for r in rows["P1"] if r["res"] == res and not r["variant"]}
            if not e["sr"] < 0.6 * e["av"]:
                fail(f"P1 n = {res}: correction error {e['sr']} not below 0.6 x AV's {e['av']}")
        print("ok P1: the correction's error is below 0.6 x AV's at every resolution")
    if rerun:
        r = subprocess.run(rerun, capture_output=True, text=True)
        if r.returncode != 0:
            fail(f"rerun failed:\n{r.stdout}{r.stderr}")
        todo = [ln for ln in r.stdout.splitlines() if "to run" in ln and not ln.strip().endswith(" 0 to run")]
        if todo:
            fail("rerun ran again: " + "; ".join(todo))
        print("ok: a second study run found every run cached")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
