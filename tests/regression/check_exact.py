#!/usr/bin/python3
"""Checks of the exact solutions in tools/exact/ by properties a wrong solver
cannot meet: conservation across every wave to round-off, relations derived
independently of the solver's own equations, integrals of the profiles.

  check_exact.py riemann|noh|sedov|contact|measure

Each group prints one line per check and exits 1 at the first failure."""
import math
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from exact import contact, measure, noh, riemann, sedov  # noqa: E402

FAILED = []


def check(name, value, bound):
    ok = bool(abs(value) <= bound)
    print(f"{'PASS' if ok else 'FAIL'} {name}: {value:.3e} (bound {bound:.1e})")
    if not ok:
        FAILED.append(name)


def gauss_integral(f, a, b, pieces, n=40):
    """int_a^b f(x) dx, Gauss-Legendre on each piece between the given breaks
    (a smooth f on each piece: exact to round-off)."""
    xg, wg = np.polynomial.legendre.leggauss(n)
    edges = np.unique(np.clip(np.concatenate([[a, b], pieces]), a, b))
    total = 0.0
    for lo, hi in zip(edges[:-1], edges[1:]):
        x = 0.5 * (hi - lo) * xg + 0.5 * (hi + lo)
        total += 0.5 * (hi - lo) * np.sum(wg * f(x))
    return total


# --- Riemann ------------------------------------------------------------------
RIEMANN_CASES = {
    # name: rho_l, u_l, p_l, rho_r, u_r, p_r, gamma
    "Sod": (1.0, 0.0, 1.0, 0.125, 0.0, 0.1, 1.4),
    "strong shock (p ratio 1e5)": (1.0, 0.0, 1000.0, 1.0, 0.0, 0.01, 1.4),
    "two rarefactions": (1.0, -2.0, 0.4, 1.0, 2.0, 0.4, 1.4),
    "two shocks": (5.99924, 19.5975, 460.894, 5.99242, -6.19633, 46.0950, 1.4),
    "left shock, moving": (0.125, 0.5, 0.1, 1.0, 0.0, 1.0, 5.0 / 3.0),
    "two gammas": (1.0, 0.0, 1.0, 0.125, 0.0, 0.1, (1.4, 5.0 / 3.0)),
}


def rankine_hugoniot(a, b, S, g_a, g_b):
    """Relative jumps of mass, momentum and energy flux in the frame of a wave of speed S."""
    def fluxes(s, g):
        w = s["u"] - S
        E = s["p"] / (g - 1.0) + 0.5 * s["rho"] * w * w
        return np.array([s["rho"] * w, s["rho"] * w * w + s["p"], (E + s["p"]) * w])
    fa, fb = fluxes(a, g_a), fluxes(b, g_b)
    scale = np.abs(fa) + np.abs(fb) + 1e-300
    return float(np.max(np.abs(fa - fb) / scale))


def riemann_checks():
    t = 0.2
    for name, (rl, ul, pl, rr, ur, pr, g) in RIEMANN_CASES.items():
        s = riemann.RiemannSolution(rl, ul, pl, rr, ur, pr, gamma=g, x0=0.0)
        gl, gr = s.L.g, s.R.g
        sp = s.wave_speeds()
        eps = 1e-9
        one = lambda x: {k: float(v[0]) for k, v in s.sample([x], t).items()}  # noqa: E731
        # Each shock: the sampled states just either side satisfy Rankine-Hugoniot to round-off.
        for side, g_out in (("left", gl), ("right", gr)):
            if f"{side}_shock" in sp:
                S = sp[f"{side}_shock"]
                a, b = one(S * t - eps), one(S * t + eps)
                check(f"Riemann {name}: Rankine-Hugoniot across the {side} shock", rankine_hugoniot(a, b, S, g_out, g_out), 1e-13)
        # Contact: pressure and velocity continuous (the two star states share p*, u*).
        a, b = one(s.u_star * t - eps), one(s.u_star * t + eps)
        check(f"Riemann {name}: p and u continuous at the contact",
              max(abs(a["p"] - b["p"]) / s.p_star, abs(a["u"] - b["u"]) / (abs(s.u_star) + s.L.c)), 1e-13)
        # Rarefactions, independently of the solver's pressure function: the
        # Riemann invariant u +- 2c/(g-1) and p rho^-g are the same at the two
        # ends of the fan, and in it the characteristic u -+ c equals x/t.
        for side, K, sign in (("left", s.L, -1), ("right", s.R, +1)):
            if f"{side}_head" in sp:
                rs = s.rho_star_l if sign < 0 else s.rho_star_r
                cs = math.sqrt(K.g * s.p_star / rs)
                inv = K.u - sign * 2 * K.c / (K.g - 1) - (s.u_star - sign * 2 * cs / (K.g - 1))
                ent = (s.p_star / rs ** K.g) / (K.p / K.rho ** K.g) - 1
                head, tail = sp[f"{side}_head"], sp[f"{side}_tail"]
                xs = np.linspace(head, tail, 9)[1:-1] * t
                f = s.sample(xs, t)
                char = np.max(np.abs(f["u"] + sign * np.sqrt(K.g * f["p"] / f["rho"]) - xs / t))
                check(f"Riemann {name}: {side} fan Riemann invariant and isentropy", max(abs(inv) / K.c, abs(ent)), 1e-13)
                check(f"Riemann {name}: {side} fan characteristic u {'-+'[sign > 0]} c = x/t", char / K.c, 1e-13)
        # Conservation over [-X, X]: the integrals change only by the boundary fluxes.
        X = 1.05 * max(abs(v) for v in sp.values()) * t
        breaks = np.array(list(sp.values())) * t
        gam = lambda x: np.where(x < s.u_star * t, gl, gr)  # noqa: E731
        dens = {
            "mass": lambda x: s.sample(x, t)["rho"],
            "momentum": lambda x: (lambda f: f["rho"] * f["u"])(s.sample(x, t)),
            "energy": lambda x: (lambda f: f["p"] / (gam(x) - 1) + 0.5 * f["rho"] * f["u"] ** 2)(s.sample(x, t)),
        }
        El, Er = pl / (gl - 1) + 0.5 * rl * ul ** 2, pr / (gr - 1) + 0.5 * rr * ur ** 2
        start = {"mass": X * (rl + rr), "momentum": X * (rl * ul + rr * ur), "energy": X * (El + Er)}
        flux_in = {"mass": rl * ul - rr * ur, "momentum": rl * ul ** 2 + pl - rr * ur ** 2 - pr,
                   "energy": (El + pl) * ul - (Er + pr) * ur}
        for q, f in dens.items():
            now = gauss_integral(f, -X, X, breaks)
            ref = start[q] + t * flux_in[q]
            check(f"Riemann {name}: {q} over the tube = initial + boundary fluxes", (now - ref) / (abs(start[q]) + abs(t * flux_in[q]) + 1), 1e-13)
    # Sod's star state, from the two relations the solver does not solve
    # jointly: the left rarefaction (invariant + isentropy) gives u*(p*), the
    # right shock's Hugoniot gives u*(p*) too; brentq on their difference.
    from scipy.optimize import brentq
    g, z = 1.4, 0.4 / 2.8
    cl = math.sqrt(1.4)
    u_raref = lambda p: 2 * cl / (g - 1) * (1 - p ** z)  # noqa: E731
    u_shock = lambda p: (p - 0.1) * math.sqrt((2 / ((g + 1) * 0.125)) / (p + (g - 1) / (g + 1) * 0.1))  # noqa: E731
    p_ind = brentq(lambda p: u_raref(p) - u_shock(p), 0.1, 1.0, xtol=1e-16, rtol=1e-15)
    s = riemann.sod()
    check("Sod: p* against the independent root of rarefaction and Hugoniot", s.p_star / p_ind - 1, 1e-13)
    check("Sod: u* against the independent root", s.u_star / u_raref(p_ind) - 1, 1e-13)
    # Mirror symmetry: the mirrored problem gives the mirrored solution.
    m = riemann.RiemannSolution(0.125, 0.0, 0.1, 1.0, 0.0, 1.0, gamma=1.4)
    x = np.linspace(-0.4, 0.4, 101)
    a, b = s.sample(x + 0.5, 0.2), m.sample(-x, 0.2)
    check("Sod: mirror symmetry", max(np.max(np.abs(a["rho"] - b["rho"])), np.max(np.abs(a["u"] + b["u"]))), 1e-14)


# --- Noh ----------------------------------------------------------------------
def noh_checks():
    for g in (5.0 / 3.0, 1.4):
        s1 = noh.NohSolution(gamma=g, d=1)
        check(f"Noh gamma {g:.4g}, planar: post-shock density / rho0 = (g+1)/(g-1)", s1.rho_post / ((g + 1) / (g - 1)) - 1, 1e-15)
        for d in (1, 2, 3):
            s = noh.NohSolution(gamma=g, u0=2.0, rho0=3.0, d=d)
            t = 0.7
            R = s.shock_position(t)
            a = {k: float(v[0]) for k, v in s.sample([R * (1 + 1e-12)], t).items()}  # ahead
            b = {k: float(v[0]) for k, v in s.sample([R * (1 - 1e-12)], t).items()}  # behind
            check(f"Noh gamma {g:.4g}, d {d}: Rankine-Hugoniot at the shock", rankine_hugoniot(a, b, s.shock_speed, g, g), 1e-11)
            check(f"Noh gamma {g:.4g}, d {d}: the jump is the strong shock's", b["rho"] / a["rho"] / s.compression - 1, 1e-11)
            # Mass inside r_out equals the initial mass inside r_out + u0 t (it all flowed in).
            r_out = 3.0 * R
            k = {1: 1.0, 2: 2 * math.pi, 3: 4 * math.pi}[d]
            mass = gauss_integral(lambda r: k * r ** (d - 1) * s.sample(r, t)["rho"], 0.0, r_out, [R])
            vol = {1: 1.0, 2: math.pi, 3: 4 * math.pi / 3}[d]
            check(f"Noh gamma {g:.4g}, d {d}: mass inside r = initial mass inside r + u0 t",
                  mass / (s.rho0 * vol * (r_out + s.u0 * t) ** d) - 1, 1e-12)


# --- Sedov --------------------------------------------------------------------
def sedov_checks():
    for g, nu in ((1.4, 2), (5.0 / 3.0, 2), (1.4, 3), (1.4, 1), (1.2, 2)):
        s = sedov.SedovSolution(gamma=g, nu=nu, E=2.5, rho0=1.7)
        t = 0.3
        R = s.shock_radius(t)
        k = {1: 2.0, 2: 2 * math.pi, 3: 4 * math.pi}[nu]

        def energy(r):
            f = s.sample(r, t)
            return k * r ** (nu - 1) * (f["p"] / (g - 1) + 0.5 * f["rho"] * f["u"] ** 2)
        # Breaks at geometric radii resolve the centre (ideal-gas core).
        br = R * np.geomspace(1e-6, 1.0, 60)
        E = gauss_integral(energy, 0.0, R, br)
        check(f"Sedov gamma {g:.4g}, nu {nu}: energy of the profile = E", E / s.E - 1, 1e-4)
        M = gauss_integral(lambda r: k * r ** (nu - 1) * s.sample(r, t)["rho"], 0.0, R, br)
        vol = {1: 2.0, 2: math.pi, 3: 4 * math.pi / 3}[nu]
        check(f"Sedov gamma {g:.4g}, nu {nu}: mass behind the shock = rho0 x swept volume", M / (s.rho0 * vol * R ** nu) - 1, 1e-7)
        xi = np.linspace(0.05, 1.0, 40)
        U, G, P = s.similarity(xi)
        resid = (0.5 * G * U * U + P / (g - 1)) * (U - xi) + P * U
        check(f"Sedov gamma {g:.4g}, nu {nu}: Sedov's algebraic energy integral", np.max(np.abs(resid) / (P * U)), 1e-8)
        a = {q: float(v[0]) for q, v in s.sample([R * (1 + 1e-12)], t).items()}
        b = {q: float(v[0]) for q, v in s.sample([R * (1 - 1e-12)], t).items()}
        # (The strong-shock conditions hold for zero ambient pressure.)
        check(f"Sedov gamma {g:.4g}, nu {nu}: Rankine-Hugoniot at the shock", rankine_hugoniot(a, b, s.shock_speed(t), g, g), 1e-10)
    # R(t) ~ t^(2/(nu+2)), and time_at_radius inverts it.
    s = sedov.SedovSolution(gamma=1.4, nu=2)
    check("Sedov: R(t) ~ t^(1/2) in 2-D", s.shock_radius(4.0) / s.shock_radius(1.0) - 2.0, 1e-14)
    check("Sedov: time_at_radius inverts R(t)", s.time_at_radius(s.shock_radius(0.37)) / 0.37 - 1, 1e-14)


# --- contact ------------------------------------------------------------------
def ode_contact_time(force, m, v):
    """Contact time of m d'' = -force(d), d(0) = 0, d'(0) = v, to the return to d = 0."""
    from scipy.integrate import solve_ivp

    def back(t, y):
        return y[0]
    back.terminal, back.direction = True, -1
    # The first step leaves d = 0 before the event is armed (its value starts at 0).
    t_guess = 1.0
    sol = solve_ivp(lambda t, y: [y[1], -force(max(y[0], 0.0)) / m], (0.0, 1e3 * t_guess), [0.0, v],
                    method="DOP853", rtol=1e-12, atol=1e-20, events=back, first_step=1e-14)
    return float(sol.t_events[0][0]), float(sol.y_events[0][0][1])


def contact_checks():
    from scipy.integrate import quad
    from scipy.special import beta
    closed = 2.0 * (15.0 / 16.0) ** 0.4 * 0.4 * beta(0.4, 0.5)
    check("Hertz sphere: constant against 2 (15/16)^(2/5) (2/5) B(2/5, 1/2)", contact.hertz_constant() / closed - 1, 1e-12)
    check("Hertz sphere: constant is the textbook 2.87 to 3 digits", round(contact.hertz_constant(), 2) - 2.87, 1e-12)
    R, E, nu, rho, v = 0.01, 1e7, 0.3, 1100.0, 2.0
    sp = contact.sphere(R, E, nu, rho, v)
    Es = E / (1 - nu * nu)
    tc, vr = ode_contact_time(lambda d: 4.0 / 3.0 * Es * math.sqrt(R) * d ** 1.5, sp["mass"], v)
    check("Hertz sphere: contact time against the integrated equation of motion", sp["contact_time"] / tc - 1, 1e-8)
    check("Hertz sphere: rebound velocity = impact velocity", -vr / v - 1, 1e-8)
    dc = contact.disc(R, E, nu, rho, v)
    lc = contact.LineContact(R, E, nu)
    F = 0.7 * dc["peak_force"]
    W_num, _ = quad(lambda f: f * lc.compliance(f), 0.0, F, epsabs=0, epsrel=1e-13, limit=200)
    check("Hertz disc: stored energy in closed form = int F dd", lc.energy(F) / W_num - 1, 1e-10)
    h = 1e-6 * F
    check("Hertz disc: compliance = d(approach)/dF", (lc.approach(F + h) - lc.approach(F - h)) / (2 * h) / lc.compliance(F) - 1, 1e-7)
    check("Hertz disc: energy balance at the peak force", lc.energy(dc["peak_force"]) / (0.5 * dc["mass"] * v * v) - 1, 1e-12)
    # The law is given as d(F): invert it for the ODE.
    from scipy.optimize import brentq

    def force(d):
        if d <= 0:
            return 0.0
        return brentq(lambda f: lc.approach(f) - d, 1e-300, lc.force_limit(), xtol=1e-300, rtol=1e-15)
    tc, vr = ode_contact_time(force, dc["mass"], v)
    check("Hertz disc: contact time against the integrated equation of motion", dc["contact_time"] / tc - 1, 1e-7)
    rd = contact.rod(0.1, 70e9, 2700.0, 10.0)
    check("rod: contact time 2 L / c0", rd["contact_time"] / (0.2 / math.sqrt(70e9 / 2700.0)) - 1, 1e-15)


# --- measure ------------------------------------------------------------------
def write_snapshot(path, x, rho, u, p, t, dim=1):
    import h5py
    n = len(rho)
    with h5py.File(path, "w") as f:
        f.attrs["time"], f.attrs["dim"], f.attrs["particles"] = t, dim, n
        f["x"] = x if dim > 1 else x.reshape(n)
        f["v"] = u if dim > 1 else u.reshape(n)
        f["rho"], f["p"] = rho, p
        f["m"] = rho * (1.0 / n)  # equal volumes
        f["body"] = np.zeros(n)


def measure_checks():
    s = riemann.sod(x0=0.0)
    t, n = 0.2, 4000
    x = (np.arange(n) + 0.5) / n - 0.5
    f = s.sample(x, t)
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "000000.h5")
        write_snapshot(path, x, f["rho"], f["u"], f["p"], t)
        m = measure.measure(measure.read_snapshot(path), s)
        check("measure: the exact profile has L1 errors 0", max(m["l1_rho"], m["l1_u"], m["l1_p"]), 1e-15)
        check("measure: the exact profile's shock position", m["shock_position"] - m["shock_position_exact"], 1.0 / n)
        # A profile lagging by dl: L1 of rho = sum of |jumps| x dl / length.
        dl = 0.01
        g = s.sample(x + dl, t)
        write_snapshot(path, x, g["rho"], g["u"], g["p"], t)
        m = measure.measure(measure.read_snapshot(path), s)
        check("measure: shock position of a profile shifted by 0.01", m["shock_position"] - (m["shock_position_exact"] - dl), 2.0 / n)
        jump = (1.0 - s.rho_star_l) + (s.rho_star_l - s.rho_star_r) + (s.rho_star_r - 0.125)
        check("measure: L1 density of a shifted profile = total jump x shift", m["l1_rho"] / (jump * dl) - 1, 0.02)
        # Radial: a 2-D Sedov profile on a lattice.
        sd = sedov.SedovSolution(gamma=1.4, nu=2)
        t = 0.05
        k = np.arange(-200, 200) + 0.5
        X, Y = np.meshgrid(k / 200.0, k / 200.0)
        pos = np.stack([X.ravel(), Y.ravel()], axis=1)
        r = np.linalg.norm(pos, axis=1)
        fs = sd.sample(r, t)
        vel = pos / r[:, None] * fs["u"][:, None]
        write_snapshot(path, pos, fs["rho"], vel, fs["p"], t, dim=2)
        m = measure.measure(measure.read_snapshot(path), sd)
        check("measure: 2-D Sedov exact profile, L1 errors 0", max(m["l1_rho"], m["l1_u"], m["l1_p"]), 1e-14)
        check("measure: 2-D Sedov shock radius within one bin", m["shock_position"] / sd.shock_radius(t) - 1, 2.0 / 200 / sd.shock_radius(t))


def main(argv):
    groups = {"riemann": riemann_checks, "noh": noh_checks, "sedov": sedov_checks,
              "contact": contact_checks, "measure": measure_checks}
    for g in argv or groups:
        groups[g]()
    if FAILED:
        print(f"{len(FAILED)} checks failed")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
