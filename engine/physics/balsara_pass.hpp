// Balsara (1995) switch: the AV of particle i is scaled by
//   f_i = |div v_i| / (|div v_i| + |curl v_i| + 1e-4 c_i / h_i),
// so Pi_ij gets the factor (f_i + f_j)/2 (through alpha_ij, beta_ij in
// momentum_pass.hpp's per-particle-alpha path). Compression keeps its
// viscosity (f ~ 1); shear and rotation, where the Monaghan term
// v_ij . x_ij < 0 also fires but no shock is to be captured, lose it
// (f ~ 0). In a bending beam the velocity field is mostly rotation, and AV
// acting on it is what took the Parkes cantilever to 0.36 of its
// rigid-plastic deflection (README, P6).
// div v and curl v come from the velocity gradient L of pair pass 1 when
// the scene has strength (kernel-gradient corrected if that is on);
// otherwise this pass sums its own SPH velocity gradient over the pairs.
// Reads: L or (x, v, m, rho: pairs), c, h. Writes: alpha_av.
#pragma once
#include <cmath>
#include <vector>

#include "parallel/pair_loop.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D, bool HaveL>
class BalsaraPass final : public Pass<D> {
 public:
  explicit BalsaraPass(Real alpha) : alpha_(alpha) {}
  std::string name() const override { return "balsara"; }
  Stage stage() const override { return Stage::Constitutive; }
  std::string terms() const override {
    return std::string("Balsara switch: alpha_i = ") + std::to_string(alpha_) +
           " |div v| / (|div v| + |curl v| + 1e-4 c/h), from " +
           (HaveL ? "the velocity gradient L" : "its own SPH velocity gradient");
  }
  void run(StepContext<D>& ctx) override {
    using Mat = typename Dim<D>::Mat;
    auto& P = ctx.P;
    const std::vector<Mat>* L = &P.L;
    if constexpr (!HaveL) {
      velocity_gradient(ctx);
      L = &grad_;
    }
    for_each_particle(P.owned, [&](std::size_t i) {
      const Mat& g = (*L)[i];
      const Real div = std::abs(g.trace());
      Real curl2 = 0.0;  // |curl v|^2 from the antisymmetric part of L
      for (int a = 0; a < D; ++a)
        for (int b = a + 1; b < D; ++b) curl2 += (g(a, b) - g(b, a)) * (g(a, b) - g(b, a));
      const Real f = div / (div + std::sqrt(curl2) + 1e-4 * P.c[i] / P.h[i]);
      P.alpha_av[i] = alpha_ * f;
    });
  }

 private:
  void velocity_gradient(StepContext<D>& ctx) {
    using Vec = typename Dim<D>::Vec;
    using Mat = typename Dim<D>::Mat;
    auto& P = ctx.P;
    grad_.assign(P.size(), Mat::Zero());
    const bool contact = !ctx.active.empty();
    for_each_pair(ctx.pairs, [&](std::size_t k, const Pair<D>& pr) {
      if (contact && !ctx.active[k]) return;
      const int i = pr.i, j = pr.j;
      const Vec g = pr.F * pr.xij;
      const Mat vg = (P.v[i] - P.v[j]) * g.transpose();
      grad_[i] -= (P.m[j] / P.rho[j]) * vg;
      grad_[j] -= (P.m[i] / P.rho[i]) * vg;
    });
  }

  Real alpha_;
  std::vector<typename Dim<D>::Mat> grad_;
};

}  // namespace sphlua
