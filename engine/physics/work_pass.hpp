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
// Reads: v, m, pair_force, pair_force_split, (active). Writes: de_old.
#pragma once
#include "physics/momentum_pass.hpp"
#include "physics/stress.hpp"
#include "parallel/pair_loop.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D, bool AV, bool Strength, bool ArtStress, bool Contact, bool Volume = false>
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
    // The old momentum pass kept, per pair, the force f_ij (stress,
    // artificial-stress and AV parts) and the difference of the two own-stress
    // parts d_ij = f_i - f_j: each particle's share of the work on the new
    // velocity is then -1/2 v_ij . (f_ij +- d_ij) (own stress whole, the rest
    // halved, as momentum_pass.hpp books it), two dot products.
    for_each_pair(ctx.pairs, [&](std::size_t k, const Pair<D>& pr) {
      if constexpr (Contact) if (!ctx.active[k]) return;
      const int i = pr.i, j = pr.j;
      const Vec vij = P.v[i] - P.v[j];
      const Real w = -0.5 * vij.dot(ctx.pair_force[k]);
      const Real d = -0.5 * vij.dot(ctx.pair_force_split[k]);
      P.de_old[i] += P.m[j] * (w + d);
      P.de_old[j] += P.m[i] * (w - d);
    });
  }
};

}  // namespace sphlua
