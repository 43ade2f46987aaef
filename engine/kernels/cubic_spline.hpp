// Cubic B-spline kernel (Monaghan & Lattanzio 1985), formulation.md section 2.
//   f(q) = 1 - 1.5 q^2 + 0.75 q^3   (0 <= q < 1)
//        = 0.25 (2 - q)^3           (1 <= q < 2),   W = sigma_d / h^d f(q)
#pragma once
#include <numbers>

#include "core/types.hpp"

namespace sphlua {

template <int D>
struct CubicSpline {
  static constexpr Real support = 2.0;  // in units of h
  static constexpr const char* name = "cubic spline";
  static constexpr Real sigma() {
    if constexpr (D == 1) return 2.0 / 3.0;
    else if constexpr (D == 2) return 10.0 / (7.0 * std::numbers::pi);
    else return 1.0 / std::numbers::pi;
  }
  static Real norm(Real h) {
    Real hd = h;
    for (int k = 1; k < D; ++k) hd *= h;
    return sigma() / hd;
  }
  static Real W(Real r, Real h) {
    const Real q = r / h;
    Real f = 0.0;
    if (q < 1.0) f = 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    else if (q < 2.0) { const Real t = 2.0 - q; f = 0.25 * t * t * t; }
    return norm(h) * f;
  }
  // W and (dW/dr)/r together, with one division for 1/h (pair loops
  // evaluate them for every pair in every pass; W() and dWdr() take four).
  // Equal to W(r, h) and dWdr(r, h)/r to round-off.
  static void W_F(Real r, Real h, Real& W, Real& F) { W_F_inv(r, 1.0 / h, W, F); }
  // The same from ih = 1/h (a pair loop whose h_i = h_j takes 1/h_i, kept
  // per particle, and saves the division: parallel/pair_loop.hpp).
  static void W_F_inv(Real r, Real ih, Real& W, Real& F) {
    const Real q = r * ih;
    Real ihd = ih;
    for (int k = 1; k < D; ++k) ihd *= ih;
    const Real nrm = sigma() * ihd;
    Real f = 0.0, df = 0.0;
    if (q < 1.0) { f = 1.0 - 1.5 * q * q + 0.75 * q * q * q; df = -3.0 * q + 2.25 * q * q; }
    else if (q < 2.0) { const Real t = 2.0 - q; f = 0.25 * t * t * t; df = -0.75 * t * t; }
    W = nrm * f;
    F = r > 0 ? nrm * ih * df / r : 0.0;
  }
  // dW/dr
  static Real dWdr(Real r, Real h) {
    const Real q = r / h;
    Real df = 0.0;
    if (q < 1.0) df = -3.0 * q + 2.25 * q * q;
    else if (q < 2.0) { const Real t = 2.0 - q; df = -0.75 * t * t; }
    return norm(h) * df / h;
  }
};

}  // namespace sphlua
