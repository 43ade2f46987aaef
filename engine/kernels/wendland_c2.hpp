// Wendland C2 kernel (Wendland 1995; Dehnen & Aly 2012 normalisation),
// support 2h, q = r/h, u = q/2:
//   1-D: W = 5/(8h)        (1 - u)^3 (1 + 3u)
//   2-D: W = 7/(4 pi h^2)  (1 - u)^4 (1 + 4u)
//   3-D: W = 21/(16 pi h^3)(1 - u)^4 (1 + 4u)
// Positive Fourier transform: no pairing instability at large hdx, the reason
// to prefer it over the cubic spline for 2-D and 3-D solids.
#pragma once
#include <numbers>

#include "core/types.hpp"

namespace sphlua {

template <int D>
struct WendlandC2 {
  static constexpr Real support = 2.0;
  static constexpr const char* name = "Wendland C2";
  static constexpr Real sigma() {
    if constexpr (D == 1) return 5.0 / 8.0;
    else if constexpr (D == 2) return 7.0 / (4.0 * std::numbers::pi);
    else return 21.0 / (16.0 * std::numbers::pi);
  }
  static Real norm(Real h) {
    Real hd = h;
    for (int k = 1; k < D; ++k) hd *= h;
    return sigma() / hd;
  }
  static Real W(Real r, Real h) {
    const Real u = 0.5 * r / h;
    if (u >= 1.0) return 0.0;
    const Real t = 1.0 - u;
    if constexpr (D == 1) return norm(h) * t * t * t * (1.0 + 3.0 * u);
    else return norm(h) * t * t * t * t * (1.0 + 4.0 * u);
  }
  // W and (dW/dr)/r together, one division for 1/h (see cubic_spline.hpp).
  static void W_F(Real r, Real h, Real& W, Real& F) { W_F_inv(r, 1.0 / h, W, F); }
  // The same from ih = 1/h (a pair loop whose h_i = h_j takes 1/h_i, kept
  // per particle, and saves the division: parallel/pair_loop.hpp).
  static void W_F_inv(Real r, Real ih, Real& W, Real& F) {
    const Real u = 0.5 * r * ih;
    W = 0.0;
    F = 0.0;
    if (u >= 1.0) return;
    Real ihd = ih;
    for (int k = 1; k < D; ++k) ihd *= ih;
    const Real nrm = sigma() * ihd;
    const Real t = 1.0 - u;
    if constexpr (D == 1) {
      W = nrm * t * t * t * (1.0 + 3.0 * u);
      F = r > 0 ? nrm * (-12.0 * u * t * t) * 0.5 * ih / r : 0.0;
    } else {
      W = nrm * t * t * t * t * (1.0 + 4.0 * u);
      F = r > 0 ? nrm * (-20.0 * u * t * t * t) * 0.5 * ih / r : 0.0;
    }
  }
  static Real dWdr(Real r, Real h) {
    const Real u = 0.5 * r / h;
    if (u >= 1.0) return 0.0;
    const Real t = 1.0 - u;
    // d/du, then du/dr = 1/(2h)
    if constexpr (D == 1) return norm(h) * (-12.0 * u * t * t) * 0.5 / h;
    else return norm(h) * (-20.0 * u * t * t * t) * 0.5 / h;
  }
};

}  // namespace sphlua
