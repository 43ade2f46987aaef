// The Shaw-Reid correction's shock limiter (docs/formulation.md 6): where a
// shock is, the AV is the shock capturing itself, and the correction, which
// subtracts the kernel-smoothed AV, would remove it (the shock then runs
// ahead or lags: 1.6 % of the domain in Sod's tube at 400 particles, with
// the jump smeared). So the correction smooths, instead of a_av, the AV of
// the pairs away from shocks,
//   a_av_limited_i = - sum_j m_j (1 - f_i)(1 - f_j) Pi_ij grad_i W_ij
// (and de_av_limited likewise), with the shock weight f of
// physics/shock_indicator.hpp, f = xi / (xi + shock_xi), xi = max(-div v, 0) h / c.
// The weight is the pair's, symmetric in i and j, so the limited field is a
// sum of equal and opposite pair terms like a_av: sum_i m_i a_av_limited_i
// = 0, and the conservative form keeps total momentum exactly (and energy:
// its energy term is v . <a> whatever the field it smooths). A pair with a
// particle in a shock (f -> 1) keeps its AV; an elastic wave or a slow
// contact (xi ~ v / c, f of a few per cent) has nearly all of it given back.
// This pass writes f per particle, after the EOS (c of this evaluation) and
// before the mirror ghosts take their state; the momentum pass sums the
// limited field with the AV.
// Reads: drho, rho, h, c. Writes: shock_f.
#pragma once
#include <string>

#include "parallel/pair_loop.hpp"
#include "physics/shock_indicator.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D>
class CorrectionLimiterPass final : public Pass<D> {
 public:
  explicit CorrectionLimiterPass(Real xi0) : xi0_(xi0) {}
  std::string name() const override { return "correction_limiter"; }
  Stage stage() const override { return Stage::Eos; }
  std::string terms() const override {
    return "correction's shock limiter: f = xi / (xi + " + std::to_string(xi0_) +
           "), xi = max(-div v, 0) h / c; the correction gives back the AV of pair ij weighted by (1 - f_i)(1 - f_j)";
  }
  void run(StepContext<D>& ctx) override {
    auto& P = ctx.P;
    for_each_particle(P.owned, [&](std::size_t i) {
      P.shock_f[i] = shock_weight(P.drho[i], P.rho[i], P.h[i], P.c[i], xi0_);
    });
  }

 private:
  Real xi0_;
};

}  // namespace sphlua
