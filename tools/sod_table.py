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
import sys

import sphlua_run

DECK = "decks/sod.lua"  # relative to the tree, where the runs start: summary.json names it so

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


PREAMBLE = ("decks/sod.lua (gamma 1.4, (1, 0, 1) | (0.125, 0, 0.1), t = 0.2, equal spacing unless noted, "
            "mirror walls at the tube's ends). L1 errors are volume-weighted means over the tube [-0.5, 0.5]; the "
            "density's is relative to the left state (rho = 1), the others are absolute. Shock position error over "
            "the domain length (1). Order: observed order of the L1 density error from the resolution above. "
            "Target at n = 400: L1 density < 1 %, |shock error| < 1 %.")
COLUMNS = [
    ("L1 rho / rho_L", lambda r: f"{100 * r['l1_rho_rel']:.3f} %"),
    ("L1 u", lambda r: f"{r['l1_u']:.4f}"),
    ("L1 p", lambda r: f"{r['l1_p']:.4f}"),
    ("shock error / L", lambda r: f"{100 * r['shock_position_err']:+.3f} %"),
    ("order", sphlua_run.order_text),
]


def main(argv=None):
    return sphlua_run.resolution_table(
        argv, __doc__, DECK, "results/sod", "200,400,800,1600", VARIANTS,
        ("l1_rho_rel", "l1_u", "l1_p", "shock_position_err"),
        "Sod's shock tube: errors against the exact solution", PREAMBLE, COLUMNS)


if __name__ == "__main__":
    sys.exit(main())
