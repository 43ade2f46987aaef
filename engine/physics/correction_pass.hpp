// Pair pass 3: the acceleration correction of Shaw & Reid (2009),
// formulation.md section 6, and two variants beyond the paper.
//   paper:        <a_av>_i = sum_j (m_j/rho_j) a_av_j W_ij     (j = i included, W(0, h_i))
//                 <de_av>_i likewise;  a_i -= lambda <a_av>_i,  de_i -= lambda <de_av>_i
//   shepard:      both sums divided by s_i = sum_j (m_j/rho_j) W_ij, so a
//                 constant field is reproduced also near free surfaces (the
//                 weights are then a convex combination, as Shaw & Reid 2009b
//                 describe the subtracted term)
//   conservative: particle j hands its AV momentum change m_j a_av_j to its
//                 neighbours with weights phi_j(i) = (m_i/rho_i) W_ij / s_j that
//                 sum to one: m_i <a_av>_i = sum_j m_j a_av_j phi_j(i), so the
//                 correction changes total momentum by exactly zero; its energy
//                 term is de_i = lambda v_i . <a_av>_i, which makes
//                 sum_i m_i (de_i + v_i . da_i) = 0 exactly (booked on the old
//                 and new accelerations like the other work terms).
// What stays, a_av - <a_av>, is the AV acceleration below the kernel scale:
// it damps particle-scale noise, while the resolved part that drains kinetic
// energy from the physical response is given back.
// Needs a_av of every neighbour, hence its own pass after pair pass 2.
// Reads: m, rho, h, v, a_av, de_av, (active). Writes: a, de or de_new,
// a_av_smooth, de_av_smooth.
#pragma once
#include <vector>

#include "parallel/pair_loop.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

enum class CorrectionVariant { Paper, Shepard, Conservative };

template <int D, class Kernel, bool Contact, CorrectionVariant V>
class ShawReidCorrectionPass final : public Pass<D> {
 public:
  explicit ShawReidCorrectionPass(Real lambda) : lambda_(lambda) {}
  std::string name() const override { return "correction"; }
  Stage stage() const override { return Stage::Correction; }
  std::string terms() const override {
    const char* v = V == CorrectionVariant::Paper ? "paper's kernel sum"
                  : V == CorrectionVariant::Shepard ? "Shepard-normalised" : "conservative (momentum exact)";
    return std::string("Shaw-Reid acceleration correction, ") + v + ": a -= lambda <a_av>, " +
           (V == CorrectionVariant::Conservative ? "de += lambda v . <a_av>" : "de -= lambda <de_av>") +
           " (lambda = " + std::to_string(lambda_) + ")";
  }

  void run(StepContext<D>& ctx) override {
    auto& P = ctx.P;
    const std::size_t n = P.size();
    auto active = [&](std::size_t k) {
      if constexpr (Contact) return ctx.active[k] != 0;
      else { (void)k; return true; }
    };
    if constexpr (V != CorrectionVariant::Paper) {
      shepard_.resize(n);
      for_each_particle(n, [&](std::size_t i) { shepard_[i] = P.m[i] / P.rho[i] * Kernel::W(0.0, P.h[i]); });
      for_each_pair(ctx.pairs, [&](std::size_t k, const Pair<D>& pr) {
        if (!active(k)) return;
        shepard_[pr.i] += P.m[pr.j] / P.rho[pr.j] * pr.W;
        shepard_[pr.j] += P.m[pr.i] / P.rho[pr.i] * pr.W;
      });
    }
    // source_j: what particle j spreads; smoothing weight of j at i: V_j W_ij
    // (paper, Shepard) or m_j V_i W_ij / (m_i s_j) (conservative).
    for_each_particle(n, [&](std::size_t i) {
      const Real w = P.m[i] / P.rho[i] * Kernel::W(0.0, P.h[i]);
      Real f = w;
      if constexpr (V == CorrectionVariant::Conservative) f = w / shepard_[i];
      P.a_av_smooth[i] = f * P.a_av[i];
      P.de_av_smooth[i] = f * P.de_av[i];
    });
    for_each_pair(ctx.pairs, [&](std::size_t k, const Pair<D>& pr) {
      if (!active(k)) return;
      const int i = pr.i, j = pr.j;
      Real wj = P.m[j] / P.rho[j] * pr.W, wi = P.m[i] / P.rho[i] * pr.W;  // weight of j at i, of i at j
      if constexpr (V == CorrectionVariant::Conservative) {
        const Real vi = wi, vj = wj;
        wj = P.m[j] * vi / (P.m[i] * shepard_[j]);
        wi = P.m[i] * vj / (P.m[j] * shepard_[i]);
      }
      P.a_av_smooth[i] += wj * P.a_av[j];
      P.a_av_smooth[j] += wi * P.a_av[i];
      P.de_av_smooth[i] += wj * P.de_av[j];
      P.de_av_smooth[j] += wi * P.de_av[i];
    });
    for_each_particle(n, [&](std::size_t i) {
      if constexpr (V == CorrectionVariant::Shepard) {
        P.a_av_smooth[i] /= shepard_[i];
        P.de_av_smooth[i] /= shepard_[i];
      }
      P.a[i] -= lambda_ * P.a_av_smooth[i];
      if constexpr (V == CorrectionVariant::Conservative) P.de_new[i] += lambda_ * P.v[i].dot(P.a_av_smooth[i]);
      else P.de[i] -= lambda_ * P.de_av_smooth[i];
    });
  }

 private:
  Real lambda_;
  std::vector<Real> shepard_;
};

// The conservative variant's energy term on the old correction, paired with
// the new one above as the leapfrog work terms are (see physics/work_pass.hpp).
// Reads: v, a_av_smooth (from the last correction pass). Writes: de_old.
template <int D>
class CorrectionWorkPass final : public Pass<D> {
 public:
  explicit CorrectionWorkPass(Real lambda) : lambda_(lambda) {}
  std::string name() const override { return "correction_work_old"; }
  Stage stage() const override { return Stage::Work; }
  std::string terms() const override { return "energy of the old conservative correction on v^{n+1/2}"; }
  void run(StepContext<D>& ctx) override {
    auto& P = ctx.P;
    for_each_particle(P.owned, [&](std::size_t i) { P.de_old[i] += lambda_ * P.v[i].dot(P.a_av_smooth[i]); });
  }

 private:
  Real lambda_;
};

}  // namespace sphlua
