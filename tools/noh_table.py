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
import sys

import sphlua_run

DECK = "decks/noh.lua"  # relative to the tree, where the runs start: summary.json names it so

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


PREAMBLE = ("decks/noh.lua (cold ideal gas, rho0 = 1, u0 = 1, onto a mirror wall at x = 0, t = 0.6, n particles "
            "over [0, 1], hdx 1.3, AV alpha 1, beta 2, gamma 5/3 unless noted). Post-shock density: the "
            "volume-weighted mean over 0.3 to 0.8 of the exact shock position, against rho0 (gamma + 1) / "
            "(gamma - 1). Shock position error relative to the exact position. L1 errors are volume-weighted means "
            "over [0, 2 x the exact shock position]; the density's is relative to the post-shock density. Order: "
            "observed order of the L1 density error from the resolution above. Target: post-shock density within "
            "2 % with variable h, converging.")
COLUMNS = [
    ("rho_post error", lambda r: f"{100 * r['rho_post_err']:+.2f} %"),
    ("shock error", lambda r: f"{100 * r['shock_position_err']:+.2f} %"),
    ("L1 rho / rho_2", lambda r: f"{100 * r['l1_rho_rel']:.2f} %"),
    ("L1 u", lambda r: f"{r['l1_u']:.4f}"),
    ("L1 p", lambda r: f"{r['l1_p']:.4f}"),
    ("order", sphlua_run.order_text),
]


def main(argv=None):
    return sphlua_run.resolution_table(
        argv, __doc__, DECK, "results/noh", "100,200,400,800", VARIANTS,
        ("rho_post_err", "shock_position_err", "l1_rho_rel", "l1_u", "l1_p"),
        "Noh's planar problem: errors against the exact solution", PREAMBLE, COLUMNS)


if __name__ == "__main__":
    sys.exit(main())
