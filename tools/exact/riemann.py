"""Exact solution of the Riemann problem for the 1-D Euler equations of an
ideal gas (p = (gamma - 1) rho e), left and right states at rest or moving,
each side with its own gamma if wanted.

The star pressure p* solves f_L(p*) + f_R(p*) + (u_R - u_L) = 0, with f_K
the velocity change across the left or right wave: a shock (p > p_K) from
the Rankine-Hugoniot conditions, a rarefaction (p <= p_K) from the Riemann
invariant u +- 2c/(gamma - 1) and isentropy (Toro, Riemann Solvers and
Numerical Methods for Fluid Dynamics, ch. 4). f is monotone and concave, so
Newton's iteration from the two-rarefaction guess converges; it is safeguarded
by bisection on a bracket. The solution is sampled in the similarity variable
(x - x0) / t.

  s = RiemannSolution(rho_l=1, u_l=0, p_l=1, rho_r=0.125, u_r=0, p_r=0.1, gamma=1.4)
  s.p_star, s.u_star, s.rho_star_l, s.rho_star_r, s.shock_positions(t)
  s.sample(x, t)  ->  {"rho", "u", "p", "e"}
"""
import math

import numpy as np


class VacuumError(ValueError):
    """The data generate a vacuum (the two rarefactions separate)."""


def sod(x0=0.5, gamma=1.4):
    """Sod's shock tube: (1, 0, 1) | (0.125, 0, 0.1), diaphragm at x0."""
    return RiemannSolution(1.0, 0.0, 1.0, 0.125, 0.0, 0.1, gamma=gamma, x0=x0)


class _Side:
    def __init__(self, rho, u, p, gamma):
        if not (rho > 0 and p > 0 and gamma > 1):
            raise ValueError(f"a Riemann state needs rho > 0, p > 0, gamma > 1 (got {rho}, {p}, {gamma})")
        self.rho, self.u, self.p, self.g = float(rho), float(u), float(p), float(gamma)
        self.c = math.sqrt(self.g * self.p / self.rho)
        self.A = 2.0 / ((self.g + 1.0) * self.rho)
        self.B = (self.g - 1.0) / (self.g + 1.0) * self.p

    def f(self, p):
        """Velocity jump across this side's wave to pressure p, and df/dp."""
        if p > self.p:  # shock
            q = math.sqrt(self.A / (p + self.B))
            return (p - self.p) * q, q * (1.0 - 0.5 * (p - self.p) / (p + self.B))
        g = self.g
        r = (p / self.p) ** ((g - 1.0) / (2.0 * g))
        # df/dp = (p/p_K)^(-(g+1)/(2g)) / (rho_K c_K)
        return 2.0 * self.c / (g - 1.0) * (r - 1.0), (p / self.p) ** (-(g + 1.0) / (2.0 * g)) / (self.rho * self.c)

    def rho_star(self, p):
        g = self.g
        if p > self.p:
            ratio = p / self.p
            k = (g - 1.0) / (g + 1.0)
            return self.rho * (ratio + k) / (k * ratio + 1.0)
        return self.rho * (p / self.p) ** (1.0 / g)

    def shock_speed(self, p, sign):
        """Speed of this side's shock to pressure p (sign -1 left, +1 right)."""
        g = self.g
        return self.u + sign * self.c * math.sqrt((g + 1.0) / (2.0 * g) * p / self.p + (g - 1.0) / (2.0 * g))


class RiemannSolution:
    def __init__(self, rho_l, u_l, p_l, rho_r, u_r, p_r, gamma=1.4, x0=0.0, tol=1e-15):
        gl, gr = (gamma, gamma) if np.isscalar(gamma) else gamma
        self.L, self.R = _Side(rho_l, u_l, p_l, gl), _Side(rho_r, u_r, p_r, gr)
        self.x0 = float(x0)
        L, R = self.L, self.R
        du = R.u - L.u
        if 2 * L.c / (L.g - 1) + 2 * R.c / (R.g - 1) <= du:
            raise VacuumError("the initial data generate a vacuum (u_R - u_L >= 2 c_L/(gL-1) + 2 c_R/(gR-1))")
        self.p_star = self._solve_pressure(du, tol)
        fl, _ = L.f(self.p_star)
        fr, _ = R.f(self.p_star)
        self.u_star = 0.5 * (L.u + R.u) + 0.5 * (fr - fl)
        self.rho_star_l = L.rho_star(self.p_star)
        self.rho_star_r = R.rho_star(self.p_star)
        self.left_is_shock = self.p_star > L.p
        self.right_is_shock = self.p_star > R.p

    def _solve_pressure(self, du, tol):
        L, R = self.L, self.R
        F = lambda p: L.f(p)[0] + R.f(p)[0] + du  # noqa: E731
        # Bracket: F is increasing in p, F(0+) < 0 (no vacuum), grow hi until F > 0.
        lo, hi = 0.0, max(L.p, R.p)
        while F(hi) < 0:
            lo, hi = hi, 2.0 * hi
        # Two-rarefaction estimate (exact when both waves are rarefactions and gammas agree).
        g = L.g
        z = (g - 1.0) / (2.0 * g)
        p = ((L.c + R.c - 0.5 * (g - 1.0) * du) / (L.c / L.p ** z + R.c / R.p ** z)) ** (1.0 / z)
        if not (lo < p < hi):
            p = 0.5 * (lo + hi)
        for _ in range(200):
            fl, dl = L.f(p)
            fr, dr = R.f(p)
            val = fl + fr + du
            if val > 0:
                hi = p
            else:
                lo = p
            new = p - val / (dl + dr)
            if not (lo < new < hi):
                new = 0.5 * (lo + hi)
            if abs(new - p) <= tol * (new + p):
                return new
            p = new
        raise RuntimeError("Riemann solver: the pressure iteration did not converge")

    # --- wave structure ---------------------------------------------------
    def wave_speeds(self):
        """Speeds of the wave edges, left to right: a dict with 'left_shock'
        or ('left_head', 'left_tail'), 'contact', and 'right_shock' or
        ('right_tail', 'right_head')."""
        L, R, ps, us = self.L, self.R, self.p_star, self.u_star
        s = {"contact": us}
        if self.left_is_shock:
            s["left_shock"] = L.shock_speed(ps, -1)
        else:
            cs = L.c * (ps / L.p) ** ((L.g - 1.0) / (2.0 * L.g))
            s["left_head"], s["left_tail"] = L.u - L.c, us - cs
        if self.right_is_shock:
            s["right_shock"] = R.shock_speed(ps, +1)
        else:
            cs = R.c * (ps / R.p) ** ((R.g - 1.0) / (2.0 * R.g))
            s["right_tail"], s["right_head"] = us + cs, R.u + R.c
        return s

    def shock_positions(self, t):
        """Positions of the shocks at time t, by side ('left' / 'right')."""
        s = self.wave_speeds()
        return {side: self.x0 + s[f"{side}_shock"] * t for side in ("left", "right") if f"{side}_shock" in s}

    # --- sampling -----------------------------------------------------------
    def sample(self, x, t):
        """rho, u, p, e at positions x (array) and time t > 0."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        if t <= 0:
            raise ValueError("sample the Riemann solution at t > 0 (t = 0 is the initial discontinuity)")
        xi = (x - self.x0) / t
        rho, u, p = np.empty_like(xi), np.empty_like(xi), np.empty_like(xi)
        gam = np.empty_like(xi)
        sp = self.wave_speeds()
        left = xi < self.u_star
        for side, mask, sign in ((self.L, left, -1), (self.R, ~left, +1)):
            name = "left" if sign < 0 else "right"
            g = side.g
            gam[mask] = g
            rs = self.rho_star_l if sign < 0 else self.rho_star_r
            xs = xi[mask]
            r, v, q = np.empty_like(xs), np.empty_like(xs), np.empty_like(xs)
            if f"{name}_shock" in sp:
                S = sp[f"{name}_shock"]
                outer = (xs < S) if sign < 0 else (xs > S)
                r[outer], v[outer], q[outer] = side.rho, side.u, side.p
                r[~outer], v[~outer], q[~outer] = rs, self.u_star, self.p_star
            else:
                head, tail = sp[f"{name}_head"], sp[f"{name}_tail"]
                outer = (xs < head) if sign < 0 else (xs > head)
                inner = (xs > tail) if sign < 0 else (xs < tail)
                fan = ~outer & ~inner
                r[outer], v[outer], q[outer] = side.rho, side.u, side.p
                r[inner], v[inner], q[inner] = rs, self.u_star, self.p_star
                # Inside the fan the characteristics x/t = u -+ c fan out from the origin.
                k = 2.0 / (g + 1.0)
                c = k * (side.c - sign * 0.5 * (g - 1.0) * (side.u - xs[fan]))
                v[fan] = k * (-sign * side.c + 0.5 * (g - 1.0) * side.u + xs[fan])
                r[fan] = side.rho * (c / side.c) ** (2.0 / (g - 1.0))
                q[fan] = side.p * (c / side.c) ** (2.0 * g / (g - 1.0))
            rho[mask], u[mask], p[mask] = r, v, q
        return {"rho": rho, "u": u, "p": p, "e": p / ((gam - 1.0) * rho)}
