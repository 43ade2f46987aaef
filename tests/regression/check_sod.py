#!/usr/bin/python3
"""Checks a run of decks/sod.lua against tools/exact: the deck's own Lua
Riemann solver (its star state and shock speed in summary.json) against the
Python one, and the deck's L1 errors and shock position against those that
tools/exact/measure.py computes from the run's last snapshot.

  check_sod.py OUT    (OUT holds summary.json and sod.h5)"""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from exact import measure, riemann  # noqa: E402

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
    sol = riemann.RiemannSolution(par["rho_l"], 0.0, par["p_l"], par["rho_r"], 0.0, par["p_r"], gamma=par["gamma"], x0=0.0)
    check("deck's p* against tools/exact", m["p_star_exact"] / sol.p_star - 1, 1e-13)
    check("deck's u* against tools/exact", m["u_star_exact"] / sol.u_star - 1, 1e-13)
    check("deck's left star density", m["rho_star_left_exact"] / sol.rho_star_l - 1, 1e-13)
    check("deck's right star density", m["rho_star_right_exact"] / sol.rho_star_r - 1, 1e-13)
    check("deck's shock speed", m["shock_speed_exact"] / sol.wave_speeds()["right_shock"] - 1, 1e-13)
    snap = measure.read_snapshot(os.path.join(out, "sod.h5"), -1)
    check("last snapshot is at the deck's final time", snap["time"] - m["t"], 1e-15)
    got = measure.measure(snap, sol)
    for q in ("rho", "u", "p"):
        # the same definition from the same particles: to round-off (the
        # deck's sampler is its own code, so this also checks its profile)
        check(f"deck's l1_{q} against measure()", m[f"l1_{q}"] / got[f"l1_{q}"] - 1, 1e-10)
    check("deck's shock position against measure()", m["shock_position"] - got["shock_position"], 1e-12)
    check("deck's exact shock position", m["shock_position_exact"] - got["shock_position_exact"], 1e-13)
    print(json.dumps({k: m[k] for k in ("l1_rho", "l1_rho_rel", "l1_u", "l1_p", "shock_position",
                                        "shock_position_exact", "shock_position_err")}, indent=1))
    if FAILED:
        print(f"{len(FAILED)} checks failed")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
