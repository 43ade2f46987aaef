"""Exact solutions of the verification problems, computed here (nothing
tabulated), and the measurement of a sphlua snapshot against them.

  riemann   ideal-gas Riemann problem (Sod and any other): exact solver
  noh       Noh's implosion, planar / cylindrical / spherical
  sedov     Sedov-Taylor blast wave, the similarity ODEs integrated numerically
  contact   elastic body dropped on a rigid wall: rod (waves), sphere and
            disc (Hertz, quasi-static)
  measure   L1 errors and shock position of a snapshot against a profile

Import with tools/ on sys.path (`from exact import riemann`), as tools/study.py
does for studylib. Every profile function takes positions (array) and a time
and returns a dict of arrays rho, u, p, e (u is the radial velocity for the
radial problems)."""
