// The work of the old forces on the half-step velocity, on the old pair list
// (before the neighbour rebuild), with the old P, rho and Pi:
//   de_old_i = -1/2 sum_j m_j v_ij . (sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I) . grad_i W_ij
// Leapfrog changes the kinetic energy by dt/2 sum_i m_i (a^n + a^{n+1}) . v^{n+1/2}
// (plus a bounded, telescoping term); this pass and the momentum pass give
// exactly the two halves of that as internal energy, so with AV off total
// energy is conserved up to the bounded leapfrog term, not merely to first
// order in dt, as it is when the old work is taken on the new pairs.
// Includes the artificial-stress force when enabled, so its work is booked too.
// Reads: v, m, pair_force, (active). Writes: de_old.
#pragma once
#include "physics/momentum_pass.hpp"
#include "physics/stress.hpp"
#include "parallel/pair_loop.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D, bool AV, bool Strength, bool ArtStress, bool Contact>
class WorkPass final : public Pass<D> {
 public:
  explicit WorkPass(ArtificialStressWeight<D> = {}) {}
  std::string name() const override { return "work_old"; }
  Stage stage() const override { return Stage::Work; }
  std::string terms() const override {
    return std::string(Strength ? "stress" : "pressure") + (AV ? " and AV" : "") + " work of the old forces on v^{n+1/2}";
  }
  void run(StepContext<D>& ctx) override {
    using Vec = typename Dim<D>::Vec;
    auto& P = ctx.P;
    for_each_particle(P.size(), [&](std::size_t i) { P.de_old[i] = 0.0; });
    // f_ij of the old momentum pass holds the stress, artificial-stress and
    // AV parts of the old force on this very pair list: its work on the new
    // velocity is one dot product.
    for_each_pair(ctx.pairs, [&](std::size_t k, const Pair<D>& pr) {
      if constexpr (Contact) if (!ctx.active[k]) return;
      const int i = pr.i, j = pr.j;
      const Vec vij = P.v[i] - P.v[j];
      const Real w = -0.5 * vij.dot(ctx.pair_force[k]);
      P.de_old[i] += P.m[j] * w;
      P.de_old[j] += P.m[i] * w;
    });
  }
};

}  // namespace sphlua
