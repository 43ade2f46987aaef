// The work of the old forces on the half-step velocity, on the old pair list
// (before the neighbour rebuild), with the old P, rho and Pi:
//   de_old_i = -1/2 sum_j m_j v_ij . (sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I) . grad_i W_ij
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
#include "parallel/pair_loop.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D, bool AV, bool Strength, bool ArtStress, bool Contact>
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
    for_each_particle(n, [&](std::size_t i) {
      P.de_old[i] = 0.0;
      sr2_[i] = stress_over_rho2<D, Strength>(P, static_cast<int>(i));
    });
    for_each_pair(ctx.pairs, [&](std::size_t k, const Pair<D>& pr) {
      if constexpr (Contact) if (!ctx.active[k]) return;
      const int i = pr.i, j = pr.j;
      const Vec vij = P.v[i] - P.v[j];
      const Vec g = pr.F * pr.xij;
      typename Dim<D>::Mat s = sr2_[i] + sr2_[j];
      if constexpr (ArtStress) s += asw_(pr.W, 0.5 * (P.h[i] + P.h[j])) * (P.R[i] + P.R[j]);
      Real w = -0.5 * vij.dot(s * g);
      if constexpr (AV) w += 0.5 * ctx.pair_pi[k] * vij.dot(g);
      P.de_old[i] += P.m[j] * w;
      P.de_old[j] += P.m[i] * w;
    });
  }

 private:
  ArtificialStressWeight<D> asw_;
  std::vector<typename Dim<D>::Mat> sr2_;
};

}  // namespace sphlua
