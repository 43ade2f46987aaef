#!/usr/bin/python3
"""Checks a run of decks/noh.lua against tools/exact: the deck's exact
post-shock state and shock position against tools/exact's Noh solution, and
the deck's L1 errors and shock position against those that
tools/exact/measure.py computes from the run's last snapshot.

  check_noh.py OUT    (OUT holds summary.json and noh.h5)"""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from exact import measure, noh  # noqa: E402

FAILED = []


def check(name, value, bound):
    ok = abs(value) <= bound
    print(f"{'PASS' if ok else 'FAIL'} {name}: {value:.3e} (bound {bound:.1e})")
    if not ok:
        FAILED.append(name)


def main(argv):
    out = argv[0]
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    m, par = s["metrics"], s["parameters"]
    sol = noh.NohSolution(gamma=par["gamma"], u0=par["u0"], rho0=par["rho0"], d=1)
    check("deck's post-shock density against tools/exact", m["rho_post_exact"] / sol.rho_post - 1, 1e-14)
    check("deck's post-shock pressure against tools/exact", m["p_post_exact"] / sol.p_post - 1, 1e-14)
    check("deck's exact shock position", m["shock_position_exact"] / sol.shock_position(m["t"]) - 1, 1e-14)
    snap = measure.read_snapshot(os.path.join(out, "noh.h5"), -1)
    check("last snapshot is at the deck's final time", snap["time"] - m["t"], 1e-15)
    got = measure.measure(snap, sol, region=(0.0, 2.0 * m["shock_position_exact"]))
    for q in ("rho", "u", "p"):
        # the same definition from the same particles: to round-off
        check(f"deck's l1_{q} against measure()", m[f"l1_{q}"] / got[f"l1_{q}"] - 1, 1e-10)
    check("deck's shock position against measure()", m["shock_position"] - got["shock_position"], 1e-12)
    print(json.dumps({k: m[k] for k in ("rho_post", "rho_post_err", "l1_rho_rel", "l1_u", "l1_p", "shock_position",
                                        "shock_position_exact", "shock_position_err")}, indent=1))
    if FAILED:
        print(f"{len(FAILED)} checks failed")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
