"""An elastic body dropped at speed v onto a rigid, frictionless wall: the
contact time and the rebound, from the classical theories (SI units; the
functions return dicts).

rod(L, E, rho, v)  1-D rod hitting the wall end-on, uniaxial stress (1-D wave
    theory): a compression wave of stress rho c0 v runs up the rod at
    c0 = sqrt(E / rho), reflects from the free end as tension and unloads the
    rod as it comes back; the rod leaves the wall after t_c = 2 L / c0 with
    its velocity reversed (v_rebound = v, all kinetic energy back).

sphere(R, E, nu, rho, v)  Hertz impact of a sphere (Johnson, Contact
    Mechanics, 1985, section 11.4), quasi-static: F = (4/3) E* sqrt(R) d^(3/2)
    with E* = E / (1 - nu^2) against a rigid wall. The energy balance
    m v^2 / 2 = (8/15) E* sqrt(R) d_max^(5/2) gives the largest approach, and
    t_c = 2 int_0^d_max dd / sqrt(v^2 - (16/15) E* sqrt(R) d^(5/2) / m)
        = 2 (d_max / v) int_0^1 dx / sqrt(1 - x^(5/2))
        = C (m^2 / (R E*^2 v))^(1/5),  C = 2 (15/16)^(2/5) int_0^1 ...,
    the integral computed here by quadrature (C is about 2.87; the closed form
    (2/5) B(2/5, 1/2) of the integral is the test's check).

disc(R, E, nu, rho, v)  a disc (a long cylinder, per unit thickness) in plane
    strain hitting the wall with its side: Hertz line contact. A line load F
    (per unit length) makes a strip of half-width a with a^2 = 4 F R / (pi E*);
    the approach of the disc's centre to the wall, from Johnson (1985,
    section 5.6, the approach of two cylinders in line contact, one of them
    here rigid and flat),
      d(F) = F / (pi E*) (2 ln(4 R / a) - 1),
    is not a power law (in 2-D the elastic displacement of a loaded body is
    logarithmic and depends on the body's size, here R). Its stored energy
    W(F) = int F dd = F^2 / (pi E*) (ln(4 R / a) - 3/4) (integrated in closed
    form, checked numerically by the test). The energy balance W(F_max) =
    m v^2 / 2 (m = rho pi R^2 per unit length) fixes the peak force, and the
    contact time is integrated numerically:
      t_c = 2 int_0^F_max (dd/dF) dF / sqrt(v^2 - 2 W(F) / m),
    with F = F_max (1 - s^2) to remove the square-root end singularity.
    Valid while a << R (the law's d(F) is increasing only for a < 4 R / e).

The quasi-static theories neglect the waves inside the body: the sphere and
disc results hold when the contact lasts many times the body's wave transit
time (low speeds), and the rebound velocity is then the impact velocity."""
import math

from scipy.integrate import quad
from scipy.optimize import brentq


def rod(L, E, rho, v):
    c0 = math.sqrt(E / rho)
    return {"c0": c0, "contact_time": 2.0 * L / c0, "rebound_velocity": v, "peak_stress": rho * c0 * v,
            "ke_recovery": 1.0}


def hertz_time_integral():
    """int_0^1 dx / sqrt(1 - x^(5/2)), by quadrature (integrable end singularity
    removed by x = 1 - s^2)."""
    val, _ = quad(lambda s: 2.0 * s / math.sqrt(1.0 - (1.0 - s * s) ** 2.5) if s > 0 else 2.0 / math.sqrt(2.5),
                  0.0, 1.0, epsabs=1e-14, epsrel=1e-13)
    return val


def hertz_constant():
    """C in t_c = C (m^2 / (R E*^2 v))^(1/5) (about 2.87)."""
    return 2.0 * (15.0 / 16.0) ** 0.4 * hertz_time_integral()


def sphere(R, E, nu, rho, v):
    Es = E / (1.0 - nu * nu)
    m = rho * 4.0 / 3.0 * math.pi * R ** 3
    d_max = (15.0 * m * v * v / (16.0 * Es * math.sqrt(R))) ** 0.4
    tc = hertz_constant() * (m * m / (R * Es * Es * v)) ** 0.2
    return {"E_star": Es, "mass": m, "max_approach": d_max, "contact_time": tc,
            "peak_force": 4.0 / 3.0 * Es * math.sqrt(R) * d_max ** 1.5,
            "contact_radius_max": math.sqrt(R * d_max), "rebound_velocity": v, "ke_recovery": 1.0}


class LineContact:
    """Hertz line contact of a disc of radius R on a rigid flat, per unit length."""

    def __init__(self, R, E, nu):
        self.R, self.Es = float(R), E / (1.0 - nu * nu)

    def half_width(self, F):
        return math.sqrt(4.0 * F * self.R / (math.pi * self.Es))

    def approach(self, F):
        if F <= 0:
            return 0.0
        return F / (math.pi * self.Es) * (2.0 * math.log(4.0 * self.R / self.half_width(F)) - 1.0)

    def compliance(self, F):
        """dd/dF."""
        return (2.0 * math.log(4.0 * self.R / self.half_width(F)) - 2.0) / (math.pi * self.Es)

    def energy(self, F):
        if F <= 0:
            return 0.0
        return F * F / (math.pi * self.Es) * (math.log(4.0 * self.R / self.half_width(F)) - 0.75)

    def force_limit(self):
        """The force at which a = 4 R / e, where d(F) stops increasing."""
        return (4.0 * self.R / math.e) ** 2 * math.pi * self.Es / (4.0 * self.R)


def disc(R, E, nu, rho, v):
    lc = LineContact(R, E, nu)
    m = rho * math.pi * R * R
    ke = 0.5 * m * v * v
    F_hi = lc.force_limit()
    if lc.energy(F_hi) <= ke:
        raise ValueError("disc: the impact is too strong for Hertz line contact (contact half-width near R)")
    F_max = brentq(lambda F: lc.energy(F) - ke, 1e-300, F_hi, xtol=1e-300, rtol=1e-15)

    def integrand(s):  # F = F_max (1 - s^2); dF = -2 F_max s ds
        F = F_max * (1.0 - s * s)
        v2 = v * v - 2.0 * lc.energy(F) / m
        if s == 0.0 or v2 <= 0.0:  # limit: v^2 ~ 2 F_max^2 s^2 compliance(F_max) / m
            return 2.0 * F_max * lc.compliance(F_max) / math.sqrt(2.0 * F_max ** 2 * lc.compliance(F_max) / m)
        return 2.0 * F_max * s * lc.compliance(F) / math.sqrt(v2)

    half, _ = quad(integrand, 0.0, 1.0, epsabs=0.0, epsrel=1e-11, limit=200)
    return {"E_star": lc.Es, "mass": m, "peak_force": F_max, "max_approach": lc.approach(F_max),
            "contact_half_width_max": lc.half_width(F_max), "contact_time": 2.0 * half,
            "rebound_velocity": v, "ke_recovery": 1.0}
