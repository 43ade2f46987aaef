#!/usr/bin/python3
"""Elastic-plastic reference for P6 (the Parkes cantilever), independent of SPH.

Rigid-perfectly-plastic theory (16.6 mm at V0 = 10 m/s) ignores elasticity,
and with an input energy only ~8x (V0 = 10) or ~2x (V0 = 5) the beam's
elastic capacity that matters: the V0^2 trend is a rigid-plastic statement.
This tool integrates the same problem as decks/parkes.lua with a beam model:
Euler-Bernoulli cantilever (small deflection, no shear), Hermite elements,
fibre sections (each fibre elastic-perfectly-plastic in plane strain: modulus
E/(1-nu^2), yield 2Y/sqrt(3), the same yield that gives the theory's M0),
clamped at x = 0, with the striker a rigid square block H x H beyond the tip
(mass G, its rotary inertia, centroid H/2 past x = L) moving at V0 while the
beam is at rest. Explicit central differences, no damping.

It reports what the deck reports: the block's first maximum deflection, the
next minimum (the elastic rebound), their mean (the deck's permanent
deflection), and also the mean over the second half of the run (after a few
elastic cycles), which checks that the first-swing mean is a fair estimate.

  tools/parkes_reference.py                   V0 = 5, 10, 15 m/s
  tools/parkes_reference.py --v0 10 --elements 80 --fibres 60   refinement
  tools/parkes_reference.py --v0 1 --yield 1e15  elastic: the first period
"""
import argparse
import json
import math

import numpy as np


def rigid_plastic_mm(V0, rho0, H, L, Y, gamma):
    m = rho0 * H
    M0 = 2 / math.sqrt(3) * Y * H ** 2 / 4
    return 1e3 * (2 * gamma ** 2 * m * L ** 2 * V0 ** 2 / (3 * M0)
                  * (math.log(1 + 1 / (2 * gamma)) + 1 / (2 * (1 + 2 * gamma))))


def run(V0, a):
    Ep = a.E / (1 - a.nu ** 2)                  # plane strain bending modulus
    Yf = 2 / math.sqrt(3) * a.yield_stress      # plane-strain yield of a fibre
    m = a.rho0 * a.H                            # beam mass per unit length and depth
    G = a.gamma * m * a.L
    e = a.H / 2                                 # block centroid beyond the tip node
    J = G * a.H ** 2 / 6                        # square block about its centroid
    n, le = a.elements, a.L / a.elements
    # 3-point Gauss on each element; fibres through the depth (midpoint rule)
    gp = np.array([0.5 - math.sqrt(15) / 10, 0.5, 0.5 + math.sqrt(15) / 10])
    gw = np.array([5.0, 8.0, 5.0]) / 18
    yf = (np.arange(a.fibres) + 0.5) / a.fibres * a.H - a.H / 2
    dA = a.H / a.fibres
    # curvature = B . (w1, theta1, w2, theta2) of Hermite cubics
    B = np.array([[(12 * x - 6) / le ** 2, (6 * x - 4) / le,
                   (6 - 12 * x) / le ** 2, (6 * x - 2) / le] for x in gp])
    ndof = 2 * (n + 1)
    dofs = np.array([[2 * i, 2 * i + 1, 2 * i + 2, 2 * i + 3] for i in range(n)])
    # HRZ-lumped beam mass; the tip node carries the block (a 2x2 mass: offset e)
    mass = np.zeros(ndof)
    for d in dofs:
        mass[d] += [m * le / 2, m * le ** 3 / 78, m * le / 2, m * le ** 3 / 78]
    tip = np.array([[mass[-2] + G, G * e], [G * e, mass[-1] + G * e * e + J]])
    tip_inv = np.linalg.inv(tip)

    sig = np.zeros((n, 3, a.fibres))
    kappa_old = np.zeros((n, 3))

    def force(u):
        nonlocal sig, kappa_old
        kappa = u[dofs] @ B.T
        sig = np.clip(sig - Ep * (kappa - kappa_old)[:, :, None] * yf, -Yf, Yf)
        kappa_old = kappa
        moment = -(sig * yf).sum(-1) * dA
        fe = np.einsum('eg,g,gk->ek', moment, gw * le, B)
        f = np.zeros(ndof)
        np.add.at(f, dofs, fe)
        return f

    def accel(f):
        acc = np.empty(ndof)
        acc[:-2] = -f[:-2] / mass[:-2]
        acc[-2:] = tip_inv @ -f[-2:]
        acc[:2] = 0.0                           # clamped root
        return acc

    # stability: highest rotational frequency of a lumped element
    omega_max = math.sqrt(312 * Ep * a.H ** 3 / 12 / (m * le ** 4))
    dt = a.safety * 2 / omega_max
    u = np.zeros(ndof)
    v = np.zeros(ndof)
    v[-2] = -V0                                 # block (and tip node) moving down
    vh = v + 0.5 * dt * accel(force(u))
    steps = int(a.t_end / dt)
    w = np.empty(steps)
    for k in range(steps):
        u += dt * vh
        u[:2] = 0.0
        vh += dt * accel(force(u))
        w[k] = -(u[-2] + e * u[-1]) * 1e3       # block centroid, downward, mm
    t = (np.arange(steps) + 1) * dt
    imax = int(np.argmax(w))
    # the rebound minimum: the lowest point within 0.8 of an elastic period
    # after the maximum (higher modes ripple the curve: no local-minimum test)
    EI = Ep * a.H ** 3 / 12
    T_el = 2 * math.pi * math.sqrt((G + 33 / 140 * m * a.L) / (3 * EI / a.L ** 3))
    window = w[imax:imax + int(0.8 * T_el / dt)]
    k = imax + int(np.argmin(window))
    wp = 0.5 * (w[imax] + w[k])
    late = w[t > 0.5 * a.t_end]
    W_rp = rigid_plastic_mm(V0, a.rho0, a.H, a.L, a.yield_stress, a.gamma)
    return {
        "V0": V0, "elements": n, "fibres": a.fibres, "dt": dt,
        "max_deflection_mm": float(w[imax]), "t_max_ms": float(t[imax] * 1e3),
        "rebound_min_mm": float(w[k]), "t_min_ms": float(t[k] * 1e3),
        "tip_deflection_mm": float(wp), "late_mean_mm": float(late.mean()),
        "rigid_plastic_mm": W_rp, "tip_deflection_ratio": float(wp / W_rp),
    }


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--v0", type=float, nargs="+", default=[5.0, 10.0, 15.0])
    p.add_argument("--elements", type=int, default=40)
    p.add_argument("--fibres", type=int, default=40)
    p.add_argument("--t-end", type=float, default=0.04)
    p.add_argument("--safety", type=float, default=0.5, help="dt over the stability limit")
    p.add_argument("--E", type=float, default=200e9)
    p.add_argument("--nu", type=float, default=0.3)
    p.add_argument("--rho0", type=float, default=7850.0)
    p.add_argument("--yield", dest="yield_stress", type=float, default=250e6)
    p.add_argument("--L", type=float, default=0.2)
    p.add_argument("--H", type=float, default=0.01)
    p.add_argument("--gamma", type=float, default=1.0)
    p.add_argument("--json", action="store_true", help="one JSON object per V0")
    a = p.parse_args()
    rows = [run(V0, a) for V0 in a.v0]
    if a.json:
        for r in rows:
            print(json.dumps(r))
        return
    print("V0 m/s | max mm (ms) | rebound min mm (ms) | permanent mm | late mean mm | rigid-plastic mm | ratio")
    for r in rows:
        print("%6g | %.2f (%.2f) | %.2f (%.2f) | %.2f | %.2f | %.2f | %.3f" % (
            r["V0"], r["max_deflection_mm"], r["t_max_ms"], r["rebound_min_mm"],
            r["t_min_ms"], r["tip_deflection_mm"], r["late_mean_mm"],
            r["rigid_plastic_mm"], r["tip_deflection_ratio"]))
    if len(rows) > 1:
        for r0, r1 in zip(rows, rows[1:]):
            print("W(%g)/W(%g) = %.2f (V0^2: %.2f)" % (
                r1["V0"], r0["V0"], r1["tip_deflection_mm"] / r0["tip_deflection_mm"],
                (r1["V0"] / r0["V0"]) ** 2))


if __name__ == "__main__":
    main()
