// The work of the old forces on the half-step velocity, on the old pair list
// (before the neighbour rebuild), with the old P, rho and Pi:
//   de_old_i = 1/2 sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) v_ij . grad_i W_ij
// Leapfrog changes the kinetic energy by dt/2 sum_i m_i (a^n + a^{n+1}) . v^{n+1/2}
// (plus a bounded, telescoping term); this pass and the momentum pass give
// exactly the two halves of that as internal energy, so with AV off total
// energy is conserved to round-off in the pressure work, not merely to
// first order in dt, as it is when the old work is taken on the new pairs.
// Reads: v, m, rho, p, (pair_pi), (active). Writes: de_old.
#pragma once
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D, bool AV, bool Contact>
class WorkPass final : public Pass<D> {
 public:
  std::string name() const override { return "work_old"; }
  Stage stage() const override { return Stage::Work; }
  std::string terms() const override {
    return std::string("pressure") + (AV ? " and AV" : "") + " work of the old forces on v^{n+1/2}";
  }
  void run(StepContext<D>& ctx) override {
    using Vec = typename Dim<D>::Vec;
    auto& P = ctx.P;
    for (auto& d : P.de_old) d = 0.0;
    const auto& pairs = ctx.pairs.pairs;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      if constexpr (Contact) if (!ctx.active[k]) continue;
      const auto& pr = pairs[k];
      const int i = pr.i, j = pr.j;
      const Vec vij = P.v[i] - P.v[j];
      Real q = 0.5 * (P.p[i] / (P.rho[i] * P.rho[i]) + P.p[j] / (P.rho[j] * P.rho[j]));
      if constexpr (AV) q += 0.5 * ctx.pair_pi[k];
      const Real w = q * pr.F * vij.dot(pr.xij);
      P.de_old[i] += P.m[j] * w;
      P.de_old[j] += P.m[i] * w;
    }
  }
};

}  // namespace sphlua
