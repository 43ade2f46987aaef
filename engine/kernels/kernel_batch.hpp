// The kernel of many pairs at once, in place: on entry W[k] = r_k^2 and
// F[k] = 1/h_k, on return W and F = (dW/dr)/r of each, bitwise what
// Kernel::W_F_r2 gives (tests/unit/test_kernel_pair.cpp). The pair filter
// (neighbors/pair_list.hpp) lists a chunk's pairs first and evaluates their
// kernel after, in one loop over contiguous arrays: without the filter's
// unpredictable support test around it, the cubic spline's loop is
// branch-free and vectorised, so the square roots and divisions of
// neighbouring pairs overlap instead of each waiting for the last
// (kernel_batch.cpp).
#pragma once
#include <cstddef>
#include <type_traits>

#include "core/types.hpp"
#include "kernels/cubic_spline.hpp"
#include "kernels/wendland_c2.hpp"

namespace sphlua {

void cubic_spline_W_F_batch_1d(Real* W, Real* F, std::size_t n);
void cubic_spline_W_F_batch_2d(Real* W, Real* F, std::size_t n);
void cubic_spline_W_F_batch_3d(Real* W, Real* F, std::size_t n);

template <class Kernel>
inline void W_F_r2_batch(Real* W, Real* F, std::size_t n) {
  if constexpr (std::is_same_v<Kernel, CubicSpline<1>>) cubic_spline_W_F_batch_1d(W, F, n);
  else if constexpr (std::is_same_v<Kernel, CubicSpline<2>>) cubic_spline_W_F_batch_2d(W, F, n);
  else if constexpr (std::is_same_v<Kernel, CubicSpline<3>>) cubic_spline_W_F_batch_3d(W, F, n);
  else
    for (std::size_t k = 0; k < n; ++k) {
      const Real r2 = W[k], ih = F[k];
      Kernel::W_F_r2(r2, ih, W[k], F[k]);
    }
}

// The kernel of a scene, chosen at run time: a pair loop's body reads W and
// F from its row's batch (parallel/pair_loop.hpp), so the loop itself is one
// instantiation for both kernels; the choice costs one branch per row (batch)
// or per far pair (scalar).
template <int D>
inline void kernel_W_F_r2(bool wendland, Real r2, Real ih, Real& W, Real& F) {
  if (wendland) WendlandC2<D>::W_F_r2(r2, ih, W, F);
  else CubicSpline<D>::W_F_r2(r2, ih, W, F);
}
template <int D>
inline void kernel_W_F_r2_batch(bool wendland, Real* W, Real* F, std::size_t n) {
  if (wendland) W_F_r2_batch<WendlandC2<D>>(W, F, n);
  else W_F_r2_batch<CubicSpline<D>>(W, F, n);
}
template <int D>
inline Real kernel_W(bool wendland, Real r, Real h) {
  return wendland ? WendlandC2<D>::W(r, h) : CubicSpline<D>::W(r, h);
}

}  // namespace sphlua
