// The artificial-stress pair weight of the momentum equation
// (docs/formulation.md 7; physics/artificial_stress.hpp makes the tensors R).
#pragma once
#include <cmath>

#include "core/types.hpp"

namespace sphlua {

// Artificial stress weight f_ij^n = (W_ij / W(dx_ij, h_ij))^n with
// dx_ij = h_ij / hdx, so W(dx_ij, h_ij) = w_dx / h_ij^D for the constant
// w_dx = W(1/hdx, 1). Kernel-independent given w_dx. The pair loops take
// 1/w_dx, kept once (iw_dx, from w_dx as given: a default member initializer
// sees the members before it), instead of a division per pair.
template <int D>
struct ArtificialStressWeight {
  Real w_dx = 1.0, n = 4.0;
  Real iw_dx = 1.0 / w_dx;
  Real operator()(Real W, Real hij) const {
    Real hd = hij;
    for (int k = 1; k < D; ++k) hd *= hij;
    const Real q = W * hd * iw_dx;
    if (n == 4.0) { const Real q2 = q * q; return q2 * q2; }
    return std::pow(q, n);
  }
};

}  // namespace sphlua
