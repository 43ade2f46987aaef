#!/usr/bin/python3
"""Noh's planar problem (decks/noh.lua) over resolution, with the smoothing
length constant and variable: the post-shock density against the exact
(gamma + 1) / (gamma - 1), the shock position, the L1 errors, and the
observed convergence order of the L1 density error, in one table.

  tools/noh_table.py [--exe build/sphlua] [--out results/noh] [--jobs 2]
                     [--n 100,200,400,800] [name=value ...]

Each row's metrics are the deck's own (the exact solution in a few lines of
Lua; checked against tools/exact by tests/regression/check_noh.py). Writes
OUT/table.md and OUT/runs.csv; runs live in OUT/runs/<name>/ (a run with a
summary.json is not run again; only summary.json is kept in git)."""
import argparse
import csv
import os
import sys
import time

import sphlua_run

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DECK = "decks/noh.lua"  # run from ROOT: summary.json names the deck relative to the tree

# label, deck parameters
VARIANTS = [
    ("variable h, leapfrog CFL 0.15 [deck default]", ["smoothing=variable"]),
    ("constant h, leapfrog CFL 0.15", ["smoothing=constant"]),
    ("variable h, leapfrog CFL 0.3", ["smoothing=variable", "cfl=0.3"]),
    ("constant h, leapfrog CFL 0.3", ["smoothing=constant", "cfl=0.3"]),
    ("variable h, predictor-corrector CFL 0.3", ["smoothing=variable", "cfl=0.3", "integrator=predictor-corrector"]),
    ("constant h, predictor-corrector CFL 0.3", ["smoothing=constant", "cfl=0.3", "integrator=predictor-corrector"]),
    ("variable h, gamma 1.4", ["smoothing=variable", "gamma=1.4"]),
    ("constant h, gamma 1.4", ["smoothing=constant", "gamma=1.4"]),
]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "sphlua"))
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "noh"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--n", default="100,200,400,800")
    a, extra = ap.parse_known_args(argv)
    a.exe, a.out = os.path.abspath(a.exe), os.path.abspath(a.out)  # the runs start in ROOT
    ns = [int(x) for x in a.n.split(",")]
    rows = sphlua_run.resolution_study(a.exe, DECK, a.out, VARIANTS, ns, ("rho_post_err", "shock_position_err", "l1_rho_rel", "l1_u", "l1_p"), extra, a.jobs)
    cols = ["variant", "n", "ok", "rho_post_err", "shock_position_err", "l1_rho_rel", "l1_u", "l1_p", "order",
            "steps", "wall_s", "command"]
    with open(os.path.join(a.out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    L = ["# Noh's planar problem: errors against the exact solution", "",
         f"Made by `tools/noh_table.py` on {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}"
         + (f" (extra: {' '.join(extra)})" if extra else "") + ". decks/noh.lua (cold ideal gas, rho0 = 1, "
         "u0 = 1, onto a mirror wall at x = 0, t = 0.6, n particles over [0, 1], hdx 1.3, AV alpha 1, beta 2, "
         "gamma 5/3 unless noted). "
         "Post-shock density: the volume-weighted mean over 0.3 to 0.8 of the exact shock position, against "
         "rho0 (gamma + 1) / (gamma - 1). Shock position error relative to the exact position. L1 errors are "
         "volume-weighted means over [0, 2 x the exact shock position]; the density's is relative to the "
         "post-shock density. Order: observed order of the L1 density error from the resolution above. Target: "
         "post-shock density within 2 % with variable h, converging.", "",
         "| variant | n | rho_post error | shock error | L1 rho / rho_2 | L1 u | L1 p | order |",
         "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if not r["ok"]:
            L.append(f"| {r['variant']} | {r['n']} | failed: {r['error'][:80]} | | | | | |")
            continue
        o = f"{r['order']:.2f}" if "order" in r else "-"
        L.append(f"| {r['variant']} | {r['n']} | {100 * r['rho_post_err']:+.2f} % | "
                 f"{100 * r['shock_position_err']:+.2f} % | {100 * r['l1_rho_rel']:.2f} % | {r['l1_u']:.4f} | "
                 f"{r['l1_p']:.4f} | {o} |")
    L += ["", "Commands:", ""] + [f"    {r['command']}" for r in rows]
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write("\n".join(L) + "\n")
    print(f"wrote {a.out}/table.md and runs.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
