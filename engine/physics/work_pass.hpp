// The work of the old forces on the half-step velocity, on the old pair list
// (before the neighbour rebuild), with the old P, rho and Pi:
//   de_old_i = - sum_j m_j v_ij . (sigma_i/rho_i^2) . grad_i W_ij + 1/2 sum_j m_j Pi_ij v_ij . grad_i W_ij
//   (each particle its own stress work, AV halved: see momentum_pass.hpp)
// Leapfrog changes the kinetic energy by dt/2 sum_i m_i (a^n + a^{n+1}) . v^{n+1/2}
// (plus a bounded, telescoping term); this pass and the momentum pass give
// exactly the two halves of that as internal energy, so with AV off total
// energy is conserved up to the bounded leapfrog term, not merely to first
// order in dt, as it is when the old work is taken on the new pairs.
// Includes the artificial-stress force when enabled, so its work is booked too.
// Reads: v, m, rho, p, (S), (R), (pair_pi), (active). Writes: de_old.
#pragma once
#include "physics/momentum_pass.hpp"
#include "physics/stress.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D, bool AV, bool Strength, bool ArtStress, bool Contact, bool Volume = false>
class WorkPass final : public Pass<D> {
 public:
  explicit WorkPass(ArtificialStressWeight<D> asw = {}) : asw_(asw) {}
  std::string name() const override { return "work_old"; }
  Stage stage() const override { return Stage::Work; }
  std::string terms() const override {
    return std::string(Strength ? "stress" : "pressure") + (AV ? " and AV" : "") + " work of the old forces on v^{n+1/2}";
  }
  void run(StepContext<D>& ctx) override {
    using Vec = typename Dim<D>::Vec;
    auto& P = ctx.P;
    const std::size_t n = P.size();
    sr2_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      P.de_old[i] = 0.0;
      sr2_[i] = stress_weight<D, Strength, Volume>(P, static_cast<int>(i));
    }
    const auto& pairs = ctx.pairs.pairs;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      if constexpr (Contact) if (!ctx.active[k]) continue;
      const auto& pr = pairs[k];
      const int i = pr.i, j = pr.j;
      const Vec vij = P.v[i] - P.v[j];
      const Vec g = pr.F * pr.xij;
      // as in the momentum pass: own stress to each particle, AV and artificial stress halved
      const Real scale = pair_stress_scale<D, Volume>(P, i, j);
      const Real wi = -scale * vij.dot(sr2_[i] * g), wj = -scale * vij.dot(sr2_[j] * g);
      Real w = 0.0;
      if constexpr (ArtStress) w -= 0.5 * vij.dot((asw_(pr.W, 0.5 * (P.h[i] + P.h[j])) * (P.R[i] + P.R[j])) * g);
      if constexpr (AV) w += 0.5 * ctx.pair_pi[k] * vij.dot(g);
      P.de_old[i] += P.m[j] * (w + wi);
      P.de_old[j] += P.m[i] * (w + wj);
    }
  }

 private:
  ArtificialStressWeight<D> asw_;
  std::vector<typename Dim<D>::Mat> sr2_;
};

}  // namespace sphlua
