// The cubic spline over a batch of pairs (kernel_batch.hpp). Each function is
// compiled twice, for the x86-64 baseline (SSE2: two pairs per instruction)
// and for AVX2 (four), and the loader picks the one this CPU runs. AVX2 only,
// not FMA: a fused multiply-add rounds once where the scalar code rounds
// twice, and W and F must be bitwise the same on every machine.
#include "kernels/kernel_batch.hpp"

namespace sphlua {

namespace {

template <int D>
[[gnu::always_inline]] inline void batch(Real* __restrict W, Real* __restrict F, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) {
    Real w, f;
    CubicSpline<D>::W_F_r2_select(W[k], F[k], w, f);
    W[k] = w;
    F[k] = f;
  }
}

}  // namespace

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SPHLUA_KERNEL_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SPHLUA_KERNEL_CLONES
#endif

SPHLUA_KERNEL_CLONES void cubic_spline_W_F_batch_1d(Real* W, Real* F, std::size_t n) { batch<1>(W, F, n); }
SPHLUA_KERNEL_CLONES void cubic_spline_W_F_batch_2d(Real* W, Real* F, std::size_t n) { batch<2>(W, F, n); }
SPHLUA_KERNEL_CLONES void cubic_spline_W_F_batch_3d(Real* W, Real* F, std::size_t n) { batch<3>(W, F, n); }

}  // namespace sphlua
