#!/usr/bin/python3
"""A mass-spring chain striking a rigid wall: what any particle
discretisation of the 1-D rod keeps as vibration (docs/contact.md).

N equal masses m, nearest-neighbour springs of stiffness k and rest length
dx (the rod's E A / dx), move at -v0 onto a wall. The first mass meets the
wall by the mirror's law: it is pushed by a spring to its own image behind
the wall (rest length dx, so contact starts half a spacing off the wall and
the wall's stiffness is 2 k, that of the symmetric continuation), and only
while that spring is compressed. The chain is linear, so the result depends
on N and the wall's stiffness alone; it is integrated with the velocity
Verlet scheme at dt = 0.02 sqrt(m / k) (the continuum's contact time is
2 N dx / c, c = dx sqrt(k / m); 2 N / 0.02 steps per contact time).

  python3 tools/chain_rebound.py [N ...] [--wall 2.0]

prints, per N, the rigid-body kinetic energy after the release over the
impact's and the contact time over 2 N dx / c."""
import argparse

import numpy as np


def rebound(n_masses, wall_stiffness=2.0, dt=0.02, v0=1.0):
    """(rigid-body KE after the release / before, contact time / 2 N dx / c)
    of a chain of n_masses (m = k = dx = 1) striking the wall, the wall's
    spring wall_stiffness k."""
    n = int(n_masses)
    x = np.arange(n) + 0.5
    v = np.full(n, -float(v0))
    t_exact = 2.0 * n

    def force(x):
        f = np.zeros(n)
        s = x[1:] - x[:-1] - 1.0  # spring extension: positive pulls the masses together
        f[:-1] += s
        f[1:] -= s
        if x[0] < 0.5:
            f[0] += wall_stiffness * (0.5 - x[0])
        return f

    f = force(x)
    t, t_first, t_last = 0.0, None, None
    while t < 4.0 * t_exact:
        v += 0.5 * dt * f
        x += dt * v
        f = force(x)
        v += 0.5 * dt * f
        t += dt
        if x[0] < 0.5:
            t_first = t if t_first is None else t_first
            t_last = t
        elif t_last is not None and v.sum() > 0 and t > t_last + 0.5 * t_exact:
            break
    return (v.sum() / n / v0) ** 2, (t_last - t_first) / t_exact


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("n", nargs="*", type=int, default=[10, 20, 40, 80, 160, 320])
    ap.add_argument("--wall", type=float, default=2.0, help="the wall's stiffness over the chain's springs")
    a = ap.parse_args()
    print("| N | KE rigid | contact time / (2 N dx / c) |\n|---|---|---|")
    for n in a.n:
        ke, tc = rebound(n, a.wall)
        print(f"| {n} | {ke:.4f} | {tc:.4f} |")


if __name__ == "__main__":
    main()
