#!/usr/bin/env python3
"""One case of the hostile battery: a deck (or a command line) meant to break
sphlua, and what sphlua must do with it.

  run_case.py SPHLUA CASE.lua WORKDIR

The case's first comment lines say what to expect:

  -- expect: 2                          the exit code (negative: killed by that signal)
  -- args: --threads abc                added to the command line ({case}: the case file,
                                        {dir}: its folder, {out}: the output directory)
  -- stderr: must be a positive integer a regular expression stderr must match (repeatable)
  -- deck: none                         run without the case as the deck (args give it)
  -- timeout: 20                        seconds (default 30)

Every case must also: end within its timeout (no hang); not crash (no death
by a signal it did not ask for, no sanitizer report); leave a summary.json,
if any, that is valid JSON with the status its exit code means; and, with
exit code 2 ("nothing ran"), leave the output directory without files.
"""
import json
import os
import re
import shutil
import subprocess
import sys

STATUS = {0: "ok", 1: "lua_error", 3: "numerical", 4: "sandbox", 5: "output", 6: "interrupted"}
SANITIZER = re.compile(r"AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|runtime error: |SUMMARY: ")


def header(path):
    spec = {"expect": None, "args": "", "stderr": [], "deck": "case", "timeout": 30.0}
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            m = re.match(r"--\s*(expect|args|stderr|deck|timeout):\s?(.*)$", line.rstrip("\n"))
            if not m:
                if line.startswith("--") or not line.strip():
                    continue
                break
            key, value = m.groups()
            if key == "stderr":
                spec["stderr"].append(value)
            elif key == "expect":
                spec["expect"] = int(value)
            elif key == "timeout":
                spec["timeout"] = float(value)
            else:
                spec[key] = value
    if spec["expect"] is None:
        sys.exit(f"FAIL: {path} has no '-- expect: CODE' line")
    return spec


def main(exe, case, work):
    spec = header(case)
    name = os.path.splitext(os.path.basename(case))[0]
    out = os.path.join(work, name)
    shutil.rmtree(out, ignore_errors=True)
    args = [a.replace("{case}", case).replace("{dir}", os.path.dirname(case)).replace("{out}", out)
            for a in spec["args"].split()]
    cmd = [exe] + ([case] if spec["deck"] == "case" else []) + args
    if "--out" not in args:
        cmd += ["--out", out]
    print(" ".join(cmd))
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=spec["timeout"])
    except subprocess.TimeoutExpired:
        sys.exit(f"FAIL: no answer within {spec['timeout']} s")
    print(f"exit {r.returncode}\n--- stderr\n{r.stderr[-4000:]}")
    if SANITIZER.search(r.stderr):
        sys.exit("FAIL: a sanitizer report")
    if r.returncode != spec["expect"]:
        sys.exit(f"FAIL: exit {r.returncode}, expected {spec['expect']}")
    for pattern in spec["stderr"]:
        if not re.search(pattern, r.stderr):
            sys.exit(f"FAIL: stderr does not match {pattern!r}")
    summary = os.path.join(out, "summary.json")
    if os.path.exists(summary):
        with open(summary) as f:
            s = json.load(f)  # valid JSON, whatever the deck put in it
        want = STATUS.get(r.returncode)
        if r.returncode == 1 and s.get("status") == "internal_error":
            want = "internal_error"
        if s.get("status") != want:
            sys.exit(f"FAIL: summary.json status {s.get('status')!r}, exit {r.returncode} means {want!r}")
    if r.returncode == 2 and os.path.isdir(out):
        left = [os.path.join(d, f) for d, _, fs in os.walk(out) for f in fs]
        if left:
            sys.exit(f"FAIL: exit 2 says nothing ran, but the output directory holds {left}")
    print("PASS")


if __name__ == "__main__":
    main(*sys.argv[1:4])
