#!/usr/bin/python3
"""Checks a run of decks/sedov.lua against tools/exact: the deck's xi0 (its
own RK4 integration of the similarity equations) and exact shock radius
against tools/exact's Sedov solution, and its shock radius against the one
tools/exact/measure.py finds in the run's last snapshot (a different
estimator: the crossing of the mean of the exact densities on each side,
binned at 1.5 spacings, where the deck takes the middle of the measured
jump), within a spacing.

  check_sedov.py OUT    (OUT holds summary.json and sedov.h5)"""
import sys

from exact_run import Run
from exact import measure, sedov  # noqa: E402 (exact_run puts tools/ on the path)


def main(argv):
    run = Run(argv[0], "sedov")
    m, par = run.metrics, run.params
    sol = sedov.SedovSolution(gamma=par["gamma"], nu=2, E=par["E"], rho0=par["rho0"])
    run.check("deck's xi0 against tools/exact", m["xi0"] / sol.xi0 - 1, 1e-8)
    run.check("deck's exact shock radius", m["shock_radius_exact"] / sol.shock_radius(m["t"]) - 1, 1e-8)
    got = measure.measure(run.last_snapshot(), sol)
    if got.get("shock_position") is None:
        print("INFO measure() finds no crossing of the exact mid level (the smeared peak is below it)")
    else:
        run.check("deck's shock radius against measure()'s, in spacings",
                  (m["shock_radius"] - got["shock_position"]) / m["dx"], 1.0)
        print(f"INFO measure(): L1 rho {got['l1_rho']:.4f}, u {got['l1_u']:.4f}, p {got['l1_p']:.4f}")
    return run.finish(("xi0", "shock_radius", "shock_radius_exact", "shock_radius_err", "peak_density", "energy_err"))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
