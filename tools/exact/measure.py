"""A sphlua snapshot against an exact profile: L1 errors of density,
velocity and pressure, and the shock position.

A snapshot is one file <out>/<name>_snapshots/NNNNNN.h5 (attributes time,
dim; datasets x [n] or [n, dim], v, rho, p, m, body, ...), or the index
<out>/<name>.h5 with snapshot=K (K-th, negative from the end).

  snap = read_snapshot("out/sod/sod.h5", snapshot=-1)
  m = measure(snap, riemann.sod(x0=0), region=(-0.4, 0.4))
  m["l1_rho"], m["l1_u"], m["l1_p"], m["shock_position"], m["shock_position_exact"]

L1 errors are volume-weighted means over the particles in the region,
sum V_i |q_i - q(x_i, t)| / sum V_i with V_i = m_i / rho_i: the integral L1
norm divided by the region's size (for particles of equal volume, the plain
mean over particles). The shock position is where the measured density
crosses the mean of the exact densities ahead of and behind the shock, on
the profile ordered by x (planar) or by radius (radial: binned first, the
mean density of each ring of width `bin`), the outermost crossing in the
shock's direction of travel; for an exact profile that is the shock itself.

  python3 tools/exact/measure.py SNAPSHOT sod [--x0 0] [--region -0.4 0.4]
  python3 tools/exact/measure.py SNAPSHOT noh --gamma 1.6667 --d 1
  python3 tools/exact/measure.py SNAPSHOT sedov --gamma 1.4 --E 1 --nu 2
prints the metrics as JSON."""
import argparse
import json
import os
import sys

import h5py
import numpy as np

if __package__ in (None, ""):
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    from exact import noh, riemann, sedov  # noqa: E402
else:
    from . import noh, riemann, sedov


def read_snapshot(path, snapshot=-1):
    """Fields of one snapshot (arrays), with 'time' and 'dim'; x is [n, dim]."""
    with h5py.File(path, "r") as f:
        if "snapshots" in f:  # the index: pick one snapshot
            keys = sorted(f["snapshots"].keys())
            if not keys:
                raise ValueError(f"{path}: the index lists no snapshot")
            g = f["snapshots"][keys[snapshot]]
        else:
            g = f
        out = {"time": float(g.attrs["time"]), "dim": int(g.attrs["dim"])}
        for k in g.keys():
            out[k] = np.array(g[k])
    dim = out["dim"]
    out["x"] = out["x"].reshape(len(out["x"]), dim)
    out["v"] = out["v"].reshape(len(out["v"]), dim)
    return out


def shock_of(solution, t):
    """(position, rho ahead, rho behind, direction) of the solution's leading shock."""
    if isinstance(solution, riemann.RiemannSolution):
        pos = solution.shock_positions(t)
        side = "right" if "right" in pos else "left"
        if side not in pos:
            return None
        x = pos[side]
        s = 1.0 if side == "right" else -1.0
        ahead = solution.R.rho if side == "right" else solution.L.rho
        behind = solution.rho_star_r if side == "right" else solution.rho_star_l
        return x, ahead, behind, s
    if isinstance(solution, noh.NohSolution):
        r = solution.shock_position(t)
        return r, float(solution.pre_shock(r, t)), solution.rho_post, 1.0
    if isinstance(solution, sedov.SedovSolution):
        g = solution.gamma
        return solution.shock_radius(t), solution.rho0, solution.rho0 * (g + 1) / (g - 1), 1.0
    raise TypeError(f"no shock known for {type(solution).__name__}")


def crossing(s, q, level, direction):
    """The outermost s (in `direction`) where the piecewise-linear q(s) crosses level."""
    order = np.argsort(s) if direction > 0 else np.argsort(-s)
    s, q = s[order], q[order]
    above = np.nonzero(q >= level)[0]
    if len(above) == 0:
        return None
    i = above[-1]
    if i + 1 >= len(s):
        return float(s[i])
    f = (q[i] - level) / (q[i] - q[i + 1])
    return float(s[i] + f * (s[i + 1] - s[i]))


def binned(r, q, w, width):
    edges = np.arange(0.0, r.max() + width, width)
    idx = np.clip(np.digitize(r, edges) - 1, 0, len(edges) - 2)
    wsum = np.bincount(idx, weights=w, minlength=len(edges) - 1)
    qsum = np.bincount(idx, weights=w * q, minlength=len(edges) - 1)
    keep = wsum > 0
    return (0.5 * (edges[:-1] + edges[1:]))[keep], qsum[keep] / wsum[keep]


def measure(snap, solution, region=None, geometry=None, center=None, bodies=None, bin=None, t=None):
    """L1 errors of rho, u, p (u: x-velocity planar, radial velocity radial)
    and the shock position. geometry 'planar' (default in 1-D) uses x; 'radial'
    (default in 2-D/3-D) uses |x - center|. region = (lo, hi) in that
    coordinate; bodies = body indices (0-based) to include."""
    dim = snap["dim"]
    t = snap["time"] if t is None else t
    geometry = geometry or ("planar" if dim == 1 else "radial")
    keep = np.ones(len(snap["rho"]), dtype=bool)
    if bodies is not None:
        keep &= np.isin(snap["body"], bodies)
    x, v = snap["x"][keep], snap["v"][keep]
    rho, p, m = snap["rho"][keep], snap["p"][keep], snap["m"][keep]
    if geometry == "planar":
        s, u = x[:, 0], v[:, 0]
    else:
        c = np.zeros(dim) if center is None else np.asarray(center, dtype=float)
        d = x - c
        s = np.linalg.norm(d, axis=1)
        u = np.einsum("ij,ij->i", v, d) / np.where(s > 0, s, 1.0)
    vol = m / rho
    inside = np.ones(len(s), dtype=bool) if region is None else (s >= region[0]) & (s <= region[1])
    ex = solution.sample(s, t)
    out = {"time": t, "particles": int(inside.sum())}
    w = vol[inside]
    for name, q in (("rho", rho), ("u", u), ("p", p)):
        out[f"l1_{name}"] = float(np.sum(w * np.abs(q[inside] - ex[name][inside])) / np.sum(w))
    shock = shock_of(solution, t)
    if shock is not None:
        pos, ahead, behind, direction = shock
        level = 0.5 * (ahead + behind)
        if geometry == "radial":
            width = bin or 1.5 * float(np.median(vol)) ** (1.0 / dim)
            sb, qb = binned(s, rho, vol, width)
            out["shock_position"] = crossing(sb, qb, level, direction)
        else:
            out["shock_position"] = crossing(s, rho, level, direction)
        out["shock_position_exact"] = pos
        out["shock_level"] = level
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("snapshot")
    ap.add_argument("problem", choices=["sod", "noh", "sedov"])
    ap.add_argument("--index", type=int, default=-1, help="snapshot of an index file (default the last)")
    ap.add_argument("--x0", type=float, default=0.0, help="sod: diaphragm position")
    ap.add_argument("--gamma", type=float, default=None)
    ap.add_argument("--u0", type=float, default=1.0, help="noh: inflow speed")
    ap.add_argument("--rho0", type=float, default=1.0)
    ap.add_argument("--d", type=int, default=1, help="noh: 1 planar, 2 cylindrical, 3 spherical")
    ap.add_argument("--E", type=float, default=1.0, help="sedov: blast energy")
    ap.add_argument("--nu", type=int, default=2, help="sedov: 1, 2, 3")
    ap.add_argument("--region", type=float, nargs=2, default=None)
    a = ap.parse_args(argv)
    snap = read_snapshot(a.snapshot, a.index)
    if a.problem == "sod":
        sol = riemann.sod(x0=a.x0, gamma=a.gamma or 1.4)
    elif a.problem == "noh":
        sol = noh.NohSolution(gamma=a.gamma or 5.0 / 3.0, u0=a.u0, rho0=a.rho0, d=a.d)
    else:
        sol = sedov.SedovSolution(gamma=a.gamma or 1.4, nu=a.nu, E=a.E, rho0=a.rho0)
    print(json.dumps(measure(snap, sol, region=a.region), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
