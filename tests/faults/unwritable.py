#!/usr/bin/env python3
"""An output directory that cannot be created or written: exit code 5, a
message naming the directory and the reason, before anything runs (no file
written anywhere).

  unwritable.py SPHLUA WORKDIR
"""
import os
import shutil
import stat
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DECK = os.path.join(HERE, "rod.lua")


def expect(exe, out, words):
    r = subprocess.run([exe, DECK, "--out", out], capture_output=True, text=True)
    print(f"--out {out}: exit {r.returncode}: {r.stderr.strip()}")
    if r.returncode != 5 or out not in r.stderr or words not in r.stderr:
        sys.exit(f"FAIL: expected exit 5 and a message with {out!r} and {words!r}")
    if "summary" in r.stdout:
        sys.exit("FAIL: the run went ahead")


def main(exe, work):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    blocker = os.path.join(work, "a_file")
    open(blocker, "w").write("x")
    expect(exe, os.path.join(blocker, "out"), "Not a directory")  # cannot be created
    ro = os.path.join(work, "read_only")
    os.makedirs(ro)
    os.chmod(ro, stat.S_IRUSR | stat.S_IXUSR)
    if os.geteuid() != 0:
        expect(exe, ro, "Permission denied")  # exists, not writable
        if os.listdir(ro):
            sys.exit(f"FAIL: files written into {ro}")
    else:
        # root writes anywhere permissions allow nothing; /proc/self is a
        # directory nobody can create files in
        expect(exe, "/proc/self", "not writable")
    os.chmod(ro, stat.S_IRWXU)
    print("PASS")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
