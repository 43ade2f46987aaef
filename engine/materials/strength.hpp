// Deviatoric strength, docs/formulation.md section 4.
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

// The same update for a planar state: L and S with no out-of-plane shear
// (the xz, yz, zx, zy entries zero; the zz entries free), which is every
// tensor of a 1-D or 2-D run, plane strain and plane stress alike. The spin
// then has one entry, w = W_xy, and S_zz changes only by the elastic rate:
// the products W S - S W of the general update are written out on the
// in-plane block, the terms that are exact zeros there left out. Adding an
// exact zero changes no bit, so the result is bitwise jaumann_update's (up
// to the sign of a zero) at a fifth of its arithmetic: in the 2-D rings the
// 3x3 products were a tenth of the run (tests/unit/test_strength.cpp holds
// the two equal).
inline Mat3 jaumann_update_planar(const Mat3& S, const Mat3& L, Real mu, Real dt) {
  const Real d00 = 0.5 * (L(0, 0) + L(0, 0)), d11 = 0.5 * (L(1, 1) + L(1, 1)), d22 = 0.5 * (L(2, 2) + L(2, 2));
  const Real d01 = 0.5 * (L(0, 1) + L(1, 0)), d10 = 0.5 * (L(1, 0) + L(0, 1));
  const Real w01 = 0.5 * (L(0, 1) - L(1, 0)), w10 = 0.5 * (L(1, 0) - L(0, 1));
  const Real third = (d00 + (d11 + d22)) / 3.0;  // Eigen's trace() sums a 3-vector as a0 + (a1 + a2)
  const Real m2 = 2.0 * mu;
  const Real e00 = m2 * (d00 - third), e11 = m2 * (d11 - third), e22 = m2 * (d22 - third);
  const Real e01 = m2 * d01, e10 = m2 * d10;
  // rate(s) = elastic + W s - s W on the in-plane block; zz: elastic alone
  struct R { Real r00, r01, r10, r11, r22; };
  auto rate = [&](Real s00, Real s01, Real s10, Real s11) {
    return R{(e00 + w01 * s10) - s01 * w10, (e01 + w01 * s11) - s00 * w01,
             (e10 + w10 * s00) - s11 * w10, (e11 + w10 * s01) - s10 * w01, e22};
  };
  const Real h = 0.5 * dt;
  const R r0 = rate(S(0, 0), S(0, 1), S(1, 0), S(1, 1));
  const R r1 = rate(S(0, 0) + h * r0.r00, S(0, 1) + h * r0.r01, S(1, 0) + h * r0.r10, S(1, 1) + h * r0.r11);
  const Real o00 = S(0, 0) + dt * r1.r00, o01 = S(0, 1) + dt * r1.r01;
  const Real o10 = S(1, 0) + dt * r1.r10, o11 = S(1, 1) + dt * r1.r11;
  const Real o22 = S(2, 2) + dt * r1.r22;
  Mat3 out = Mat3::Zero();
  out(0, 0) = 0.5 * (o00 + o00);
  out(1, 1) = 0.5 * (o11 + o11);
  out(2, 2) = 0.5 * (o22 + o22);
  out(0, 1) = 0.5 * (o01 + o10);
  out(1, 0) = 0.5 * (o10 + o01);
  return out;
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
// No yield model: elastic.
struct NoYield {
  static constexpr const char* name = "elastic";
};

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
