#!/usr/bin/python3
"""Checks a run of decks/sod.lua against tools/exact: the deck's own Lua
Riemann solver (its star state and shock speed in summary.json) against the
Python one, and the deck's L1 errors and shock position against those that
tools/exact/measure.py computes from the run's last snapshot.

  check_sod.py OUT    (OUT holds summary.json and sod.h5)"""
import sys

from exact_run import Run
from exact import riemann  # noqa: E402 (exact_run puts tools/ on the path)


def main(argv):
    run = Run(argv[0], "sod")
    m, par = run.metrics, run.params
    sol = riemann.RiemannSolution(par["rho_l"], 0.0, par["p_l"], par["rho_r"], 0.0, par["p_r"], gamma=par["gamma"], x0=0.0)
    run.check("deck's p* against tools/exact", m["p_star_exact"] / sol.p_star - 1, 1e-13)
    run.check("deck's u* against tools/exact", m["u_star_exact"] / sol.u_star - 1, 1e-13)
    run.check("deck's left star density", m["rho_star_left_exact"] / sol.rho_star_l - 1, 1e-13)
    run.check("deck's right star density", m["rho_star_right_exact"] / sol.rho_star_r - 1, 1e-13)
    run.check("deck's shock speed", m["shock_speed_exact"] / sol.wave_speeds()["right_shock"] - 1, 1e-13)
    # the deck's sampler is its own code, so this also checks its profile
    got = run.same_as_measure(sol)
    run.check("deck's exact shock position", m["shock_position_exact"] - got["shock_position_exact"], 1e-13)
    return run.finish(("l1_rho", "l1_rho_rel", "l1_u", "l1_p", "shock_position", "shock_position_exact",
                       "shock_position_err"))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
