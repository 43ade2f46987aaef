// Pair pass 3: the acceleration correction of Shaw & Reid (2009),
// docs/formulation.md section 6, and two variants beyond the paper.
//   paper:        <a_av>_i = sum_j (m_j/rho_j) a_av_j W_ij     (j = i included, W(0, h_i))
//                 <de_av>_i likewise;  a_i -= lambda <a_av>_i,  de_i -= lambda <de_av>_i
//   shepard:      both sums divided by s_i = sum_j (m_j/rho_j) W_ij, so a
//                 constant field is reproduced also near free surfaces (the
//                 weights are then a convex combination, as Shaw & Reid 2009b
//                 describe the subtracted term)
//   conservative: particle j hands its AV momentum change m_j a_av_j to its
//                 neighbours with weights phi_j(i) = (m_i/rho_i) W_ij / s_j that
//                 sum to one: m_i <a_av>_i = sum_j m_j a_av_j phi_j(i), so the
//                 correction changes total momentum by exactly zero. Its energy
//                 term gives back the kinetic energy it adds, in a form that
//                 does not depend on the frame:
//                   de_i = lambda (v_i . <a_av>_i - <a_av . v>_i - de_av_i)
//                 with <a_av . v>_i = sum_j (m_j/m_i) phi_j(i) a_av_j . v_j. The
//                 first two terms are the work of the packets i receives
//                 relative to their sources' velocities, sum_j .. a_av_j .
//                 (v_i - v_j); the last gives back the AV heat of i itself,
//                 because sum_j m_j a_av_j . v_j = - sum_j m_j de_av_j (the AV's
//                 own balance, the same velocities). So sum_i m_i (de_i + v_i .
//                 da_i) = 0 to round-off, as with the plain v_i . <a_av>_i, but
//                 a body moving at 6 km/s no longer books 6 km/s x <a_av> of
//                 energy in and out of single particles (which drove e
//                 negative in hypervelocity impacts), and the AV's net heating
//                 de_av - lambda de_av stays >= 0 for lambda <= 1. Booked on the
//                 old and new accelerations like the other work terms. With
//                 mirror planes a ghost spreads its packet with its source's
//                 Shepard sum (below), so what ghosts send and receive mirror
//                 each other and the balance stays exact (free-slip and
//                 bonded planes; a no-slip plane reverses the ghost velocity).
// What stays, a_av - <a_av>, is the AV acceleration below the kernel scale:
// it damps particle-scale noise, while the resolved part that drains kinetic
// energy from the physical response is given back.
// With the shock limiter (physics/correction_limiter_pass.hpp) the field
// smoothed is a_av_limited, de_av_limited: the AV of the pairs away from
// shocks, so the shock keeps the AV that captures it.
// Needs a_av of every neighbour, hence its own pass after pair pass 2.
// Reads: m, rho, h, x, v, a_av, de_av (or a_av_limited, de_av_limited), (active, store: W).
// Writes: a, de or de_new, a_av_smooth, de_av_smooth, (conservative: av_smooth).
#pragma once
#include <memory>
#include <vector>

#include "boundaries/mirror_planes.hpp"
#include "parallel/pair_loop.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

enum class CorrectionVariant { Paper, Shepard, Conservative };

// Contact: pairs between bodies (far pairs) count only while active.
template <int D, CorrectionVariant V>
class ShawReidCorrectionPass final : public Pass<D> {
 public:
  ShawReidCorrectionPass(Real lambda, bool contact, bool limited, std::shared_ptr<const MirrorGhosts<D>> mirror)
      : lambda_(lambda), contact_(contact), limited_(limited), mirror_(std::move(mirror)) {}
  std::string name() const override { return "correction"; }
  Stage stage() const override { return Stage::Correction; }
  std::string terms() const override {
    const char* v = V == CorrectionVariant::Paper ? "paper's kernel sum"
                  : V == CorrectionVariant::Shepard ? "Shepard-normalised" : "conservative (momentum exact)";
    return std::string("Shaw-Reid acceleration correction, ") + v + ": a -= lambda <a_av>, " +
           (V == CorrectionVariant::Conservative ? "de += lambda (v . <a_av> - <a_av . v> - de_av)" : "de -= lambda <de_av>") +
           " (lambda = " + std::to_string(lambda_) + ")" +
           (limited_ ? ", of the AV away from shocks (a_av_limited)" : ", of all the AV, shocks included");
  }

  void run(StepContext<D>& ctx) override {
    auto& P = ctx.P;
    const std::size_t n = P.size();
    // m/rho per particle, once: the division the pair terms took twice per pair
    vol_.resize(n);
    for_each_particle(n, [&](std::size_t i) { vol_[i] = P.m[i] / P.rho[i]; });
    const bool wendland = ctx.pairs.wendland();
    const Vec* a_src = limited_ ? P.a_av_limited.data() : P.a_av.data();
    const Real* de_src = limited_ ? P.de_av_limited.data() : P.de_av.data();
    if constexpr (V != CorrectionVariant::Paper) {
      shepard_.resize(n);
      for_each_particle(n, [&](std::size_t i) { shepard_[i] = P.m[i] / P.rho[i] * kernel_W<D>(wendland, 0.0, P.h[i]); });
      rows(ctx, ShepardRow<false>{vol_.data(), shepard_.data(), ctx.active.data(), false},
           ShepardRow<true>{vol_.data(), shepard_.data(), ctx.active.data(), contact_});
      // A ghost's sum has only its owned neighbours (ghost-ghost pairs are
      // not listed): it takes its source's, so that its packet is spread as
      // the mirror image of its source's. Then the share of a ghost's packet
      // that owned particles receive is the share of its source's packet
      // that ghosts receive, and the energy booked balances with planes too.
      if (V == CorrectionVariant::Conservative && mirror_) {
        const auto& src = mirror_->sources();
        for (std::size_t g = 0; g < src.size(); ++g) shepard_[P.owned + g] = shepard_[static_cast<std::size_t>(src[g])];
      }
    }
    // source_j: what particle j spreads; smoothing weight of j at i: V_j W_ij
    // (paper, Shepard) or m_j V_i W_ij / (m_i s_j) (conservative).
    for_each_particle(n, [&](std::size_t i) {
      const Real w = P.m[i] / P.rho[i] * kernel_W<D>(wendland, 0.0, P.h[i]);
      Real f = w;
      if constexpr (V == CorrectionVariant::Conservative) f = w / shepard_[i];
      P.a_av_smooth[i] = f * a_src[i];
      P.de_av_smooth[i] = f * de_src[i];
      if constexpr (V == CorrectionVariant::Conservative) P.av_smooth[i] = f * a_src[i].dot(P.v[i]);
    });
    Real* av_s = V == CorrectionVariant::Conservative ? P.av_smooth.data() : nullptr;
    rows(ctx,
         SmoothRow<false>{vol_.data(), P.m.data(), shepard_.data(), a_src, de_src, P.v.data(), P.a_av_smooth.data(),
                          P.de_av_smooth.data(), av_s, ctx.active.data(), false},
         SmoothRow<true>{vol_.data(), P.m.data(), shepard_.data(), a_src, de_src, P.v.data(), P.a_av_smooth.data(),
                         P.de_av_smooth.data(), av_s, ctx.active.data(), contact_});
    for_each_particle(n, [&](std::size_t i) {
      if constexpr (V == CorrectionVariant::Shepard) {
        P.a_av_smooth[i] /= shepard_[i];
        P.de_av_smooth[i] /= shepard_[i];
      }
      P.a[i] -= lambda_ * P.a_av_smooth[i];
      if constexpr (V == CorrectionVariant::Conservative)
        P.de_new[i] += lambda_ * (P.v[i].dot(P.a_av_smooth[i]) - P.av_smooth[i] - de_src[i]);
      else P.de[i] -= lambda_ * P.de_av_smooth[i];
    });
  }

 private:
  using Vec = typename Dim<D>::Vec;

  // The kernel sums by rows (parallel/pair_loop.hpp), i's sums in Acc; W
  // from the store where the neighbour pass filled it (the leapfrog in 1-D
  // and 2-D), else from the kernel. Both are bitwise the kernel's W, so
  // either way the sums are the per-pair loop's.
  // Far: the far pairs' rows, which skip pairs the contact made inactive.
  template <class RN, class RF>
  void rows(StepContext<D>& ctx, const RN& near, const RF& far) {
    const auto& P = ctx.P;
    if (ctx.store && ctx.store->geometry)
      for_each_row_with(ctx.pairs, StoredGeometry<D>{P.x.data(), ctx.store->W.data(), ctx.store->F.data()}, near, far);
    else
      for_each_row_with(ctx.pairs, kernel_geometry(ctx.pairs, P, ih_), near, far);
  }

  // s_i = sum_j V_j W_ij (the self term is in s already).
  template <bool Far>
  struct ShepardRow {
    const Real* vol;
    Real* s;
    const unsigned char* active;
    bool contact;
    Real begin(std::size_t i) const { return s[i]; }
    void end(std::size_t i, Real acc) const { s[i] = acc; }
    void pair(Real& acc, std::size_t k, const Pair<D>& pr) const {
      if constexpr (Far) if (contact && !active[k]) return;
      acc += vol[pr.j] * pr.W;
      s[pr.j] += vol[pr.i] * pr.W;
    }
  };
  // <a_av>_i and <de_av>_i, without the self terms (in the sums already).
  template <bool Far>
  struct SmoothRow {
    const Real* vol;
    const Real* m;
    const Real* shepard;
    const Vec* a_av;
    const Real* de_av;
    const Vec* v;
    Vec* a_s;
    Real* de_s;
    Real* av_s;  // conservative: <a_av . v>
    const unsigned char* active;
    bool contact;
    struct Acc {
      Vec a;
      Real de, av;
    };
    Acc begin(std::size_t i) const {
      if constexpr (V == CorrectionVariant::Conservative) return {a_s[i], de_s[i], av_s[i]};
      else return {a_s[i], de_s[i], 0.0};
    }
    void end(std::size_t i, const Acc& acc) const {
      a_s[i] = acc.a;
      de_s[i] = acc.de;
      if constexpr (V == CorrectionVariant::Conservative) av_s[i] = acc.av;
    }
    void pair(Acc& acc, std::size_t k, const Pair<D>& pr) const {
      if constexpr (Far) if (contact && !active[k]) return;
      const int i = pr.i, j = pr.j;
      Real wj = vol[j] * pr.W, wi = vol[i] * pr.W;  // weight of j at i, of i at j
      if constexpr (V == CorrectionVariant::Conservative) {
        const Real vi = wi, vj = wj;
        wj = m[j] * vi / (m[i] * shepard[j]);
        wi = m[i] * vj / (m[j] * shepard[i]);
      }
      acc.a += wj * a_av[j];
      a_s[j] += wi * a_av[i];
      acc.de += wj * de_av[j];
      de_s[j] += wi * de_av[i];
      if constexpr (V == CorrectionVariant::Conservative) {
        acc.av += wj * a_av[j].dot(v[j]);
        av_s[j] += wi * a_av[i].dot(v[i]);
      }
    }
  };

  Real lambda_;
  bool contact_, limited_;
  std::shared_ptr<const MirrorGhosts<D>> mirror_;  // conservative form with planes, else null
  std::vector<Real> shepard_;
  std::vector<Real> vol_, ih_;  // m/rho, 1/h per particle (scratch)
};

// The conservative variant's energy term on the old correction, paired with
// the new one above as the leapfrog work terms are (see physics/work_pass.hpp):
//   de_old_i = lambda (v'_i . <a_av>_i - <a_av . v>_i - de_av_i)
// with v' the kicked velocity and <a_av . v>, de_av those of the last
// correction pass (the velocity its AV saw): the sum over particles is
// lambda sum_i m_i v'_i . <a_av>_i exactly, and the term is frame-independent
// (v' and v shift alike).
// Reads: v, a_av_smooth, av_smooth (from the last correction pass), de_av (or
// de_av_limited). Writes: de_old.
template <int D>
class CorrectionWorkPass final : public Pass<D> {
 public:
  CorrectionWorkPass(Real lambda, bool limited) : lambda_(lambda), limited_(limited) {}
  std::string name() const override { return "correction_work_old"; }
  Stage stage() const override { return Stage::Work; }
  std::string terms() const override { return "energy of the old conservative correction on v^{n+1/2}"; }
  void run(StepContext<D>& ctx) override {
    auto& P = ctx.P;
    const Real* de_src = limited_ ? P.de_av_limited.data() : P.de_av.data();
    for_each_particle(P.owned, [&](std::size_t i) {
      P.de_old[i] += lambda_ * (P.v[i].dot(P.a_av_smooth[i]) - P.av_smooth[i] - de_src[i]);
    });
  }

 private:
  Real lambda_;
  bool limited_;
};

}  // namespace sphlua
