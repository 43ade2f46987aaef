// Pair pass 3: the acceleration correction of Shaw & Reid (2009),
// formulation.md section 6. Subtracts a kernel approximation of the AV parts:
//   <a_av>_i  = sum_j (m_j/rho_j) a_av_j W_ij     (j = i included, W(0, h_i))
//   <de_av>_i = sum_j (m_j/rho_j) de_av_j W_ij
//   a_i  -= lambda <a_av>_i,   de_i -= lambda <de_av>_i
// What stays, a_av - <a_av>, is the AV acceleration below the kernel scale:
// it damps particle-scale noise, while the resolved part that drains kinetic
// energy from the physical response is given back.
// Needs a_av of every neighbour, hence its own pass after pair pass 2.
// Reads: m, rho, h, a_av, de_av, (active). Writes: a, de, a_av_smooth, de_av_smooth.
#pragma once
#include "kernels/cubic_spline.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D, class Kernel, bool Contact>
class ShawReidCorrectionPass final : public Pass<D> {
 public:
  explicit ShawReidCorrectionPass(Real lambda) : lambda_(lambda) {}
  std::string name() const override { return "correction"; }
  Stage stage() const override { return Stage::Correction; }
  std::string terms() const override {
    return "Shaw-Reid acceleration correction: a -= lambda <a_av>, de -= lambda <de_av> (lambda = " +
           std::to_string(lambda_) + ")";
  }

  void run(StepContext<D>& ctx) override {
    auto& P = ctx.P;
    const std::size_t n = P.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Real w = P.m[i] / P.rho[i] * Kernel::W(0.0, P.h[i]);
      P.a_av_smooth[i] = w * P.a_av[i];
      P.de_av_smooth[i] = w * P.de_av[i];
    }
    const auto& pairs = ctx.pairs.pairs;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      if constexpr (Contact) if (!ctx.active[k]) continue;
      const auto& pr = pairs[k];
      const int i = pr.i, j = pr.j;
      const Real wi = P.m[i] / P.rho[i] * pr.W, wj = P.m[j] / P.rho[j] * pr.W;
      P.a_av_smooth[i] += wj * P.a_av[j];
      P.a_av_smooth[j] += wi * P.a_av[i];
      P.de_av_smooth[i] += wj * P.de_av[j];
      P.de_av_smooth[j] += wi * P.de_av[i];
    }
    for (std::size_t i = 0; i < n; ++i) {
      P.a[i] -= lambda_ * P.a_av_smooth[i];
      P.de[i] -= lambda_ * P.de_av_smooth[i];
    }
  }

 private:
  Real lambda_;
};

}  // namespace sphlua
