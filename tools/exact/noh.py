"""Noh's implosion (W. F. Noh, J. Comput. Phys. 72 (1987) 78): a cold ideal
gas (p = 0, e = 0) of density rho0 moving at speed u0 towards the origin
(a wall at x = 0 in planar geometry, the axis in cylindrical, the centre in
spherical; d = 1, 2, 3). A shock stands up at the origin and runs outwards at

  D = u0 (gamma - 1) / 2;

behind it the gas is at rest with e = u0^2 / 2 (all the kinetic energy of the
inflow turned to heat) and density

  rho2 = rho0 ((gamma + 1) / (gamma - 1))^d,

pressure p2 = (gamma - 1) rho2 u0^2 / 2. Ahead of it the gas keeps its speed
and, converging, is compressed by the geometry alone:
rho1(r, t) = rho0 (1 + u0 t / r)^(d - 1). At the shock the jump is the strong
shock's (gamma + 1) / (gamma - 1) in every geometry. These follow from mass,
momentum and energy conservation across a shock moving at D into gas at rest
in the post-shock frame; tests/regression/check_exact.py verifies them against
the Rankine-Hugoniot conditions.

  NohSolution(gamma=5/3, u0=1, rho0=1, d=1).sample(r, t) -> {"rho", "u", "p", "e"}
(u is the radial velocity: -u0 ahead of the shock, 0 behind it.)"""
import numpy as np


class NohSolution:
    def __init__(self, gamma=5.0 / 3.0, u0=1.0, rho0=1.0, d=1):
        if d not in (1, 2, 3):
            raise ValueError("Noh: d is 1 (planar), 2 (cylindrical) or 3 (spherical)")
        if not (gamma > 1 and u0 > 0 and rho0 > 0):
            raise ValueError("Noh: needs gamma > 1, u0 > 0, rho0 > 0")
        self.gamma, self.u0, self.rho0, self.d = float(gamma), float(u0), float(rho0), d
        self.shock_speed = 0.5 * (self.gamma - 1.0) * self.u0
        self.compression = (self.gamma + 1.0) / (self.gamma - 1.0)  # density jump at the shock
        self.rho_post = self.rho0 * self.compression ** d
        self.e_post = 0.5 * self.u0 ** 2
        self.p_post = (self.gamma - 1.0) * self.rho_post * self.e_post

    def shock_position(self, t):
        return self.shock_speed * t

    def pre_shock(self, r, t):
        """Density ahead of the shock at radius r > 0."""
        return self.rho0 * (1.0 + self.u0 * t / np.asarray(r, dtype=float)) ** (self.d - 1)

    def sample(self, r, t):
        r = np.abs(np.atleast_1d(np.asarray(r, dtype=float)))
        behind = r < self.shock_position(t)
        safe = np.where(behind, 1.0, r)
        rho = np.where(behind, self.rho_post, self.pre_shock(safe, t))
        u = np.where(behind, 0.0, -self.u0)
        e = np.where(behind, self.e_post, 0.0)
        return {"rho": rho, "u": u, "p": (self.gamma - 1.0) * rho * e, "e": e}
