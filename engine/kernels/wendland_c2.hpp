// Wendland C2 kernel (Wendland 1995; Dehnen & Aly 2012 normalisation),
// support 2h, q = r/h, u = q/2:
//   1-D: W = 5/(8h)        (1 - u)^3 (1 + 3u)
//   2-D: W = 7/(4 pi h^2)  (1 - u)^4 (1 + 4u)
//   3-D: W = 21/(16 pi h^3)(1 - u)^4 (1 + 4u)
// Positive Fourier transform: no pairing instability at large hdx, the reason
// to prefer it over the cubic spline for 2-D and 3-D solids.
#pragma once
#include <cmath>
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
  // W and F = (dW/dr)/r together from r^2 and ih = 1/h (see cubic_spline.hpp):
  // with u = r ih / 2, dW/dr / r = W'(u) ih / (2 r) = (W'(u)/u) ih^2 / 4, and
  // W'(u)/u is a polynomial, so no division; beyond the support (u >= 1)
  // no square root either. F equals dWdr(r, h)/r to round-off, and 0 at
  // r = 0 (grad W = F x_ij is 0 there either way).
  static void W_F_r2(Real r2, Real ih, Real& W, Real& F) {
    W = 0.0;
    F = 0.0;
    if (!(r2 * (ih * ih) < 4.0)) return;
    const Real u = 0.5 * std::sqrt(r2) * ih;
    if (u >= 1.0) return;
    Real ihd = ih;
    for (int k = 1; k < D; ++k) ihd *= ih;
    const Real nrm = sigma() * ihd;
    const Real t = 1.0 - u;
    if constexpr (D == 1) {
      W = nrm * t * t * t * (1.0 + 3.0 * u);
      F = r2 > 0 ? nrm * (ih * ih) * (-3.0 * t * t) : 0.0;
    } else {
      W = nrm * t * t * t * t * (1.0 + 4.0 * u);
      F = r2 > 0 ? nrm * (ih * ih) * (-5.0 * t * t * t) : 0.0;
    }
  }
  // The same from r and h (tests, tools).
  static void W_F(Real r, Real h, Real& W, Real& F) { W_F_r2(r * r, 1.0 / h, W, F); }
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
