#!/usr/bin/python3
"""Sod's shock tube (decks/sod.lua) over resolution and dissipation options:
L1 errors of density, velocity and pressure, the shock position error, and
the observed convergence order of the density error, in one table.

  tools/sod_table.py [--exe build/sphlua] [--out results/sod] [--jobs 2]
                     [--n 200,400,800,1600] [name=value ...]

Each row's metrics are the deck's own (its Lua Riemann solver; checked
against tools/exact by tests/regression/check_sod.py). Writes OUT/table.md
and OUT/runs.csv; runs live in OUT/runs/<name>/ (a run with a summary.json
is not run again; only summary.json is kept in git)."""
import argparse
import csv
import os
import sys
import time

import sphlua_run

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DECK = "decks/sod.lua"  # run from ROOT: summary.json names the deck relative to the tree

# label, deck parameters
VARIANTS = [
    ("AV (alpha 1, beta 2), hdx 2.5 [deck default]", []),
    ("AV, hdx 1.3 (the engine's default)", ["hdx=1.3"]),
    ("AV, equal mass", ["setup=equal-mass"]),
    ("AV + correction (paper), no limiter", ["correction=shaw-reid", "form=paper", "limiter=none"]),
    ("AV + correction, conservative, no limiter", ["correction=shaw-reid", "form=conservative", "limiter=none"]),
    ("AV + limited correction (paper) [the correction's default]", ["correction=shaw-reid", "form=paper"]),
    ("AV + limited correction, conservative", ["correction=shaw-reid", "form=conservative"]),
    ("AV, Morris-Monaghan switch", ["switch=morris-monaghan"]),
]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "sphlua"))
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "sod"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--n", default="200,400,800,1600")
    a, extra = ap.parse_known_args(argv)
    a.exe, a.out = os.path.abspath(a.exe), os.path.abspath(a.out)  # the runs start in ROOT
    ns = [int(x) for x in a.n.split(",")]
    rows = sphlua_run.resolution_study(a.exe, DECK, a.out, VARIANTS, ns, ("l1_rho_rel", "l1_u", "l1_p", "shock_position_err"), extra, a.jobs)
    cols = ["variant", "n", "ok", "l1_rho_rel", "l1_u", "l1_p", "shock_position_err", "order", "steps", "wall_s", "command"]
    with open(os.path.join(a.out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    L = ["# Sod's shock tube: errors against the exact solution", "",
         f"Made by `tools/sod_table.py` on {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}"
         + (f" (extra: {' '.join(extra)})" if extra else "") + ". decks/sod.lua (gamma 1.4, (1, 0, 1) | "
         "(0.125, 0, 0.1), t = 0.2, equal spacing unless noted, mirror walls at the tube's ends). L1 errors are "
         "volume-weighted means over the tube [-0.5, 0.5]; the density's is relative to the left state "
         "(rho = 1), the others are absolute. Shock position error over the domain length (1). Order: "
         "observed order of the L1 density error from the resolution above. Target at n = 400: L1 density "
         "< 1 %, |shock error| < 1 %.", "",
         "| variant | n | L1 rho / rho_L | L1 u | L1 p | shock error / L | order |", "|---|---|---|---|---|---|---|"]
    for r in rows:
        if not r["ok"]:
            L.append(f"| {r['variant']} | {r['n']} | failed: {r['error'][:80]} | | | | |")
            continue
        o = f"{r['order']:.2f}" if "order" in r else "-"
        L.append(f"| {r['variant']} | {r['n']} | {100 * r['l1_rho_rel']:.3f} % | {r['l1_u']:.4f} | {r['l1_p']:.4f} | "
                 f"{100 * r['shock_position_err']:+.3f} % | {o} |")
    L += ["", "Commands:", ""] + [f"    {r['command']}" for r in rows]
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write("\n".join(L) + "\n")
    print(f"wrote {a.out}/table.md and runs.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
