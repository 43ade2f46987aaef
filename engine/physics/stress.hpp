// Cauchy stress over rho^2, the quantity every momentum pair term needs.
// sigma = -P I + S (tension positive, formulation.md 1).
#pragma once
#include "particles/particles.hpp"

namespace sphlua {

template <int D, bool Strength>
inline typename Dim<D>::Mat stress_over_rho2(const Particles<D>& P, int i) {
  using Mat = typename Dim<D>::Mat;
  Mat s = -P.p[i] * Mat::Identity();
  if constexpr (Strength) s += in_plane<D>(P.S[i]);
  return s / (P.rho[i] * P.rho[i]);
}

}  // namespace sphlua
