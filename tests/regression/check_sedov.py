#!/usr/bin/python3
"""Checks a run of decks/sedov.lua against tools/exact: the deck's xi0 (its
own RK4 integration of the similarity equations) and exact shock radius
against tools/exact's Sedov solution, and its shock radius against the one
tools/exact/measure.py finds in the run's last snapshot (a different
estimator: the crossing of the mean of the exact densities on each side,
binned at 1.5 spacings, where the deck takes the middle of the measured
jump), within a spacing.

  check_sedov.py OUT    (OUT holds summary.json and sedov.h5)"""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from exact import measure, sedov  # noqa: E402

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
    sol = sedov.SedovSolution(gamma=par["gamma"], nu=2, E=par["E"], rho0=par["rho0"])
    check("deck's xi0 against tools/exact", m["xi0"] / sol.xi0 - 1, 1e-8)
    check("deck's exact shock radius", m["shock_radius_exact"] / sol.shock_radius(m["t"]) - 1, 1e-8)
    snap = measure.read_snapshot(os.path.join(out, "sedov.h5"), -1)
    check("last snapshot is at the deck's final time", snap["time"] - m["t"], 1e-15)
    got = measure.measure(snap, sol)
    if got.get("shock_position") is None:
        print("INFO measure() finds no crossing of the exact mid level (the smeared peak is below it)")
    else:
        check("deck's shock radius against measure()'s, in spacings",
              (m["shock_radius"] - got["shock_position"]) / m["dx"], 1.0)
        print(f"INFO measure(): L1 rho {got['l1_rho']:.4f}, u {got['l1_u']:.4f}, p {got['l1_p']:.4f}")
    print(json.dumps({k: m[k] for k in ("xi0", "shock_radius", "shock_radius_exact", "shock_radius_err",
                                        "peak_density", "energy_err")}, indent=1))
    if FAILED:
        print(f"{len(FAILED)} checks failed")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
