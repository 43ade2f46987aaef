#!/usr/bin/python3
"""Checks a run of decks/noh.lua (planar) or decks/noh_cylindrical.lua
against tools/exact: the deck's exact post-shock state and shock position
against tools/exact's Noh solution, and the deck's L1 errors and shock
position against those that tools/exact/measure.py computes from the run's
last snapshot (planar: the same definitions, to round-off; cylindrical: the
same L1 density error, and the shock radius within a spacing, measure()
binning the profile at 1.5 spacings where the deck bins at one).

  check_noh.py OUT                (OUT holds summary.json and noh.h5)
  check_noh.py OUT cylindrical    (summary.json and noh_cylindrical.h5)"""
import sys

from exact_run import Run
from exact import measure, noh  # noqa: E402 (exact_run puts tools/ on the path)


def main(argv):
    cylindrical = len(argv) > 1 and argv[1] == "cylindrical"
    run = Run(argv[0], "noh_cylindrical" if cylindrical else "noh")
    m, par = run.metrics, run.params
    sol = noh.NohSolution(gamma=par["gamma"], u0=par["u0"], rho0=par["rho0"], d=2 if cylindrical else 1)
    run.check("deck's post-shock density against tools/exact", m["rho_post_exact"] / sol.rho_post - 1, 1e-14)
    run.check("deck's post-shock pressure against tools/exact", m["p_post_exact"] / sol.p_post - 1, 1e-14)
    run.check("deck's exact shock position", m["shock_position_exact"] / sol.shock_position(m["t"]) - 1, 1e-14)
    region = (0.0, 2.0 * m["shock_position_exact"])
    if not cylindrical:
        run.same_as_measure(sol, region=region)
        return run.finish(("rho_post", "rho_post_err", "l1_rho_rel", "l1_u", "l1_p", "shock_position",
                           "shock_position_exact", "shock_position_err"))
    got = measure.measure(run.last_snapshot(), sol, region=region)
    run.check("deck's L1 density error against measure()'s", m["l1_rho_rel"] * sol.rho_post / got["l1_rho"] - 1, 1e-10)
    run.check("deck's shock radius against measure()'s, in spacings",
              (m["shock_position"] - got["shock_position"]) / m["dx"], 1.0)
    return run.finish(("rho_post", "rho_post_err", "l1_rho_rel", "shock_position", "shock_position_exact",
                       "shock_position_err", "u_post_max"))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
