"""Sedov-Taylor point blast in an ideal gas at rest (density rho0, zero
pressure), energy E released at the origin at t = 0: planar (nu = 1, E per
unit area, both sides), cylindrical (nu = 2, E per unit length) or
spherical (nu = 3). The shock is at

  R(t) = xi0 (E t^2 / rho0)^(1 / (nu + 2)),

and behind it the flow is self-similar in xi = r / R(t):

  u = R' U(xi),  rho = rho0 G(xi),  p = rho0 R'^2 P(xi),  R' = delta R / t,
  delta = 2 / (nu + 2).

Put into mass, momentum and entropy conservation (p rho^-gamma constant
along a particle path), with w = U - xi and c^2 = gamma P / G:

  w G' + G U' = -(nu - 1) G U / xi
  w U' + P' / G = -(delta - 1) / delta U
  w (P'/P - gamma G'/G) = -2 (delta - 1) / delta

three linear equations for (G', U', P'), solved at each xi and integrated
from the strong-shock state at xi = 1,

  G = (gamma + 1) / (gamma - 1),  U = P = 2 / (gamma + 1),

inwards (in ln xi, to xi = 1e-7; below, the flow is the core's power law)
with an adaptive 8th-order Runge-Kutta at tolerance 1e-12. The energy in the
blast, E = sigma_nu rho0 R'^2 R^nu I with I = int_0^1 (G U^2 / 2 + P /
(gamma - 1)) xi^(nu - 1) dxi and sigma = 2, 2 pi, 4 pi, fixes

  xi0 = (sigma_nu delta^2 I)^(-1 / (nu + 2)).

This is Sedov's problem as set out in L. I. Sedov, Similarity and Dimensional
Methods in Mechanics (1959), ch. IV, integrated numerically instead of by his
closed form (Kamm & Timmes, LA-UR-07-2849, give that closed form in code).
The solution also obeys Sedov's algebraic energy integral,
(G U^2 / 2 + P / (gamma - 1)) (U - xi) + P U = 0 at every xi (no energy
crosses a surface moving with the similarity variable); the numerical
integration does not use it, and tests/regression/check_exact.py checks it.

Only the standard case (density falling to zero at the centre, no vacuum
core) is computed; a gamma that leads elsewhere is refused.

  s = SedovSolution(gamma=1.4, nu=2, E=1, rho0=1)
  s.xi0, s.shock_radius(t), s.sample(r, t) -> {"rho", "u", "p", "e"}
"""
import math

import numpy as np
from scipy.integrate import solve_ivp

XI_MIN = 1e-7


class SedovSolution:
    def __init__(self, gamma=1.4, nu=2, E=1.0, rho0=1.0, p0=0.0):
        if nu not in (1, 2, 3):
            raise ValueError("Sedov: nu is 1 (planar), 2 (cylindrical) or 3 (spherical)")
        if not (gamma > 1 and E > 0 and rho0 > 0):
            raise ValueError("Sedov: needs gamma > 1, E > 0, rho0 > 0")
        self.gamma, self.nu, self.E, self.rho0 = float(gamma), nu, float(E), float(rho0)
        self.p0 = float(p0)  # ambient pressure ahead of the shock (the solution assumes it is negligible)
        self.delta = 2.0 / (nu + 2.0)
        self._integrate()
        sigma = {1: 2.0, 2: 2.0 * math.pi, 3: 4.0 * math.pi}[nu]
        self.sigma = sigma
        self.energy_integral = self._I
        self.xi0 = (sigma * self.delta ** 2 * self._I) ** (-1.0 / (nu + 2.0))

    # --- the similarity ODEs ----------------------------------------------
    def _rhs(self, s, y):
        g, nu, d = self.gamma, self.nu, self.delta
        xi = math.exp(s)
        U, lnG, lnP, _ = y
        G, P = math.exp(lnG), math.exp(lnP)
        w = U - xi
        c2 = g * P / G
        k = (d - 1.0) / d
        dU = (c2 * (nu - 1) * U / xi + 2.0 * k * P / G - k * U * w) / (w * w - c2)
        dlnG = -(dU + (nu - 1) * U / xi) / w
        dlnP = -2.0 * k / w + g * dlnG
        f = 0.5 * G * U * U + P / (g - 1.0)
        # d/d(ln xi) = xi d/dxi; the last component accumulates int_xi^1 f xi^(nu-1) dxi
        return [xi * dU, xi * dlnG, xi * dlnP, -f * xi ** nu]

    def _integrate(self):
        g = self.gamma
        y0 = [2.0 / (g + 1.0), math.log((g + 1.0) / (g - 1.0)), math.log(2.0 / (g + 1.0)), 0.0]

        def stagnation(s, y):  # U = xi: a vacuum core (not the standard case)
            return y[0] - math.exp(s)
        stagnation.terminal = True

        sol = solve_ivp(self._rhs, (0.0, math.log(XI_MIN)), y0, method="DOP853", rtol=1e-12, atol=1e-14,
                        dense_output=True, events=stagnation)
        if sol.status != 0 or not np.all(np.isfinite(sol.y)):
            raise ValueError(f"Sedov: gamma = {g}, nu = {self.nu} is not the standard case "
                             "(the similarity solution has a vacuum or singular core); not computed")
        self._sol = sol
        U, lnG, lnP, I = sol.y[:, -1]
        # Below XI_MIN: U ~ xi, G ~ xi^k, P ~ const (the core's power laws), slope k from the last step.
        self._core = (U / XI_MIN, lnG, (sol.y[1, -1] - sol.y[1, -2]) / (sol.t[-1] - sol.t[-2]), lnP)
        tail = (0.5 * math.exp(lnG) * U * U + math.exp(lnP) / (g - 1.0)) * XI_MIN ** self.nu / self.nu
        self._I = I + tail

    def similarity(self, xi):
        """U, G, P at xi in [0, 1] (arrays)."""
        xi = np.atleast_1d(np.asarray(xi, dtype=float))
        U, G, P = np.empty_like(xi), np.empty_like(xi), np.empty_like(xi)
        core = xi < XI_MIN
        if np.any(~core):
            y = self._sol.sol(np.log(xi[~core]))
            U[~core], G[~core], P[~core] = y[0], np.exp(y[1]), np.exp(y[2])
        if np.any(core):
            a, lnG, k, lnP = self._core
            x = np.maximum(xi[core], 1e-300)
            U[core] = a * x
            G[core] = np.exp(lnG + k * np.log(x / XI_MIN))
            P[core] = math.exp(lnP)
        return U, G, P

    # --- physical solution ------------------------------------------------
    def shock_radius(self, t):
        return self.xi0 * (self.E * t * t / self.rho0) ** (1.0 / (self.nu + 2.0))

    def shock_speed(self, t):
        return self.delta * self.shock_radius(t) / t

    def time_at_radius(self, R):
        """The time at which the shock reaches radius R."""
        return math.sqrt((R / self.xi0) ** (self.nu + 2.0) * self.rho0 / self.E)

    def sample(self, r, t):
        r = np.abs(np.atleast_1d(np.asarray(r, dtype=float)))
        R, Rdot = self.shock_radius(t), self.shock_speed(t)
        xi = r / R
        inside = xi < 1.0
        rho = np.full_like(r, self.rho0)
        u = np.zeros_like(r)
        p = np.full_like(r, self.p0)
        if np.any(inside):
            U, G, P = self.similarity(xi[inside])
            rho[inside] = self.rho0 * G
            u[inside] = Rdot * U
            p[inside] = self.rho0 * Rdot ** 2 * P
        with np.errstate(divide="ignore"):
            e = p / ((self.gamma - 1.0) * rho)
        return {"rho": rho, "u": u, "p": p, "e": e}
