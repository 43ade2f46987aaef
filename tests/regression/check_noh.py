#!/usr/bin/python3
"""Checks a run of decks/noh.lua against tools/exact: the deck's exact
post-shock state and shock position against tools/exact's Noh solution, and
the deck's L1 errors and shock position against those that
tools/exact/measure.py computes from the run's last snapshot.

  check_noh.py OUT    (OUT holds summary.json and noh.h5)"""
import sys

from exact_run import Run
from exact import noh  # noqa: E402 (exact_run puts tools/ on the path)


def main(argv):
    run = Run(argv[0], "noh")
    m, par = run.metrics, run.params
    sol = noh.NohSolution(gamma=par["gamma"], u0=par["u0"], rho0=par["rho0"], d=1)
    run.check("deck's post-shock density against tools/exact", m["rho_post_exact"] / sol.rho_post - 1, 1e-14)
    run.check("deck's post-shock pressure against tools/exact", m["p_post_exact"] / sol.p_post - 1, 1e-14)
    run.check("deck's exact shock position", m["shock_position_exact"] / sol.shock_position(m["t"]) - 1, 1e-14)
    run.same_as_measure(sol, region=(0.0, 2.0 * m["shock_position_exact"]))
    return run.finish(("rho_post", "rho_post_err", "l1_rho_rel", "l1_u", "l1_p", "shock_position",
                       "shock_position_exact", "shock_position_err"))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
