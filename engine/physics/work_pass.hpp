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
// The old forces are recomputed, not stored per pair: between the momentum
// pass and this one only the velocity has changed (the kick), so the same
// pair_force() on the same pairs, positions, stresses, densities and sound
// speeds gives bitwise the same forces, the AV from the velocity the
// momentum pass saw (v_work). That costs one more pass of kernel and force
// arithmetic per step and saves 48 bytes per pair (2 kB per particle in 3-D).
// Reads: v, v_work, m, rho, p, S, c, h, (R, alpha_av, active). Writes: de_old,
// stress_weight (scratch).
#pragma once
#include "physics/momentum_pass.hpp"
#include "physics/stress.hpp"
#include "parallel/pair_loop.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D, bool AV, bool Strength, bool ArtStress, bool Contact, bool Switch = false, bool Volume = false>
class WorkPass final : public Pass<D> {
 public:
  WorkPass(ViscosityParams av, ArtificialStressWeight<D> asw) : av_(av), asw_(asw) {}
  std::string name() const override { return "work_old"; }
  Stage stage() const override { return Stage::Work; }
  std::string terms() const override {
    return std::string(Strength ? "stress" : "pressure") + (AV ? " and AV" : "") +
           " work of the old forces (recomputed on the old pairs) on v^{n+1/2}";
  }
  void run(StepContext<D>& ctx) override {
    using Vec = typename Dim<D>::Vec;
    auto& P = ctx.P;
    const std::size_t n = P.size();
    auto& sr2 = ctx.stress_weight;
    sr2.resize(n);
    for_each_particle(n, [&](std::size_t i) {
      P.de_old[i] = 0.0;
      sr2[i] = stress_weight<D, Strength, Volume>(P, static_cast<int>(i));
    });
    const Real eta2 = av_.eta * av_.eta;
    const std::vector<Vec>& v_av = AV ? P.v_work : P.v;
    // With f_ij the old force and d_ij = f_i - f_j the difference of its two
    // own-stress parts, each particle's share of the work on the new
    // velocity is -1/2 v_ij . (f_ij +- d_ij) (own stress whole, the rest
    // halved, as momentum_pass.hpp books it).
    for_each_pair(ctx.pairs, [&](std::size_t k, const Pair<D>& pr) {
      if constexpr (Contact) if (!ctx.active[k]) return;
      const int i = pr.i, j = pr.j;
      const Vec g = pr.F * pr.xij;
      const PairForce<D> pf = pair_force<D, AV, ArtStress, Switch, Volume>(P, sr2, v_av, pr, g, av_, asw_, eta2);
      const Vec split = pf.fi - pf.fj;
      const Vec vij = P.v[i] - P.v[j];
      const Real w = -0.5 * vij.dot(pf.f);
      const Real d = -0.5 * vij.dot(split);
      P.de_old[i] += P.m[j] * (w + d);
      P.de_old[j] += P.m[i] * (w - d);
    });
  }

 private:
  ViscosityParams av_;
  ArtificialStressWeight<D> asw_;
};

}  // namespace sphlua
