// Deviatoric strength, formulation.md section 4.
//   Jaumann rate: dS/dt = 2 mu (epsdot - tr(epsdot)/3 I) + Omega S - S Omega
//   von Mises perfectly plastic: radial return onto sqrt(3 J2) = Y, J2 = S:S/2.
// Tensors are 3x3 in every dimension (see core/types.hpp).
#pragma once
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
inline Real radial_return(Mat3& S, Real mu, Real yield) {
  const Real q = von_mises(S);
  if (q <= yield) return 0.0;
  S *= yield / q;
  return (q - yield) / (3.0 * mu);
}

}  // namespace sphlua
