// Deviatoric strength, formulation.md section 4.
//   Jaumann rate: dS/dt = 2 mu (epsdot - tr(epsdot)/3 I) + Omega S - S Omega
//   von Mises perfectly plastic: radial return onto sqrt(3 J2) = Y, J2 = S:S/2.
// Tensors are 3x3 in every dimension (see core/types.hpp).
#pragma once
#include <algorithm>
#include <cmath>

#include "core/types.hpp"

namespace sphlua {

inline Mat3 deviator(const Mat3& m) { return m - (m.trace() / 3.0) * Mat3::Identity(); }

// Advances S over dt with velocity gradient L (3x3, constant over the step).
// Midpoint in the rotation terms: second order, and a pure rotation keeps
// the invariants to O(dt^3) per step instead of forward Euler's O(dt^2).
inline Mat3 jaumann_update(const Mat3& S, const Mat3& L, Real mu, Real dt) {
  const Mat3 D = 0.5 * (L + L.transpose());
  const Mat3 W = 0.5 * (L - L.transpose());
  const Mat3 elastic = 2.0 * mu * deviator(D);
  auto rate = [&](const Mat3& s) { Mat3 r = elastic + W * s - s * W; return r; };
  const Mat3 Smid = S + 0.5 * dt * rate(S);
  Mat3 out = S + dt * rate(Smid);
  return 0.5 * (out + out.transpose());  // keep exact symmetry against round-off drift
}

inline Real von_mises(const Mat3& S) { return std::sqrt(1.5 * (S.array() * S.array()).sum()); }

// Radial return; returns the plastic strain increment (0 when elastic).
// With linear hardening modulus H the consistent increment is
// (q - Y) / (3 mu + H) and S lands on Y + H d_eps_p.
inline Real radial_return(Mat3& S, Real mu, Real yield, Real H = 0.0) {
  const Real q = von_mises(S);
  if (q <= yield) return 0.0;
  const Real deps = (q - yield) / (3.0 * mu + H);
  S *= (yield + H * deps) / q;
  return deps;
}

// Yield models: the flow stress as a function of the particle's state.
struct PerfectPlasticity {
  Real Y;
  static constexpr const char* name = "von Mises perfectly plastic";
  Real yield(Real /*eps_p*/, Real /*rate*/, Real /*e*/) const { return Y; }
  Real modulus() const { return 0.0; }
};

struct LinearHardening {
  Real Y0, H;
  static constexpr const char* name = "von Mises, linear isotropic hardening";
  Real yield(Real eps_p, Real, Real) const { return Y0 + H * eps_p; }
  Real modulus() const { return H; }
};

struct JohnsonCook {
  Real A, B, n, C, epsdot0, m, T_room, T_melt, cv;
  static constexpr const char* name = "Johnson-Cook";
  Real yield(Real eps_p, Real rate, Real e) const {
    const Real strain = A + B * (eps_p > 0 ? std::pow(eps_p, n) : 0.0);
    const Real r = rate > epsdot0 ? 1.0 + C * std::log(rate / epsdot0) : 1.0;
    Real thermal = 1.0;
    if (cv > 0 && T_melt > T_room) {
      const Real Ts = std::clamp(e / cv / (T_melt - T_room), 0.0, 1.0);
      thermal = 1.0 - std::pow(Ts, m);
    }
    return strain * r * thermal;
  }
  Real modulus() const { return 0.0; }  // explicit: the return uses the flow stress at the current state
};

}  // namespace sphlua
