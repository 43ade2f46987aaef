// Compression-only walls (docs/contact.md): a rigid plane meets a body by
// the rule of contact between bodies (physics/continuity_pass.hpp), the
// plane's mirror ghosts playing the other body. Per plane and body:
//  - the contact opens when the force the plane exerts on the body (the
//    last momentum pass's, WallState::force) turns tensile, F . n < 0: the
//    wall would pull the body towards itself;
//  - it closes again when a particle of the body comes within half a
//    lattice spacing of the plane (its own ghost within one spacing: the
//    touching distance of two bodies' particles) while approaching it.
// While open, the body's pairs with the plane's ghosts act in no pass
// (continuity, momentum and all that follow): a body whose first row starts
// anywhere inside the kernel support of the plane meets it only when it
// touches, so where inside its first spacing it starts does not matter.
// Before this rule the mirror was a symmetry plane: a body that started half
// a spacing off it was held in tension and never left (over 90 % of its
// kinetic energy stayed as strain and vibration).
// Within a closed contact, pair by pair: a ghost pair that pulls while
// receding is cut and rejoins only once back as close as when cut, as pairs
// between bodies do, so the edges of a contact patch let go of the wall
// while its centre still pushes. (The rule also sees a particle and the
// image of its neighbour move apart when the body spreads along the wall,
// as a Taylor bar's face does: docs/contact.md says what that costs.
// Judging the normal direction alone keeps pairs that pull while
// approaching; the body's net wall force then turns tensile and opens the
// whole contact: measured, a narrower Taylor face still.) A pair and its
// mirror image, (i, ghost of s) and (s, ghost of i), are one decision: both are evaluated from the
// owned particles i and s in one canonical order (smaller index first), so
// both visits compute it bitwise alike and the two halves of the pair's
// work stay equal (the mirror's energy balance rests on that).
// A ghost of another body's particle (two bodies near one wall) acts while
// those bodies are in contact and the wall touches both.
// Reads: x, v, h, body, (p, S, rho: the stress weight), the pairs, the
// ghosts' sources and planes, WallState::force. Writes: active (ghost
// pairs), WallState::closed and cut.
#pragma once
#include <algorithm>
#include <array>
#include <memory>

#include "boundaries/mirror_planes.hpp"
#include "boundaries/wall_state.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D>
class WallContact {
 public:
  using Vec = typename Dim<D>::Vec;
  using Mat = typename Dim<D>::Mat;

  WallContact(std::shared_ptr<const MirrorGhosts<D>> m, Real hdx) : m_(std::move(m)), hdx_(hdx) {}

  // `assigned`: the contact between bodies has set ctx.active this
  // evaluation (otherwise every pair starts active). weight(i): the
  // momentum equation's stress weight of owned particle i.
  template <class Weight>
  void decide(StepContext<D>& ctx, bool assigned, const Weight& weight) {
    auto& P = ctx.P;
    WallState<D>& W = *ctx.walls;
    const int nb = W.bodies;
    const std::size_t owned = P.owned;
    const auto& src = m_->sources();
    const auto& plane_of = m_->source_planes();
    // open the contacts whose force has turned tensile
    for (std::size_t pl = 0; pl < m_->planes(); ++pl) {
      if (m_->plane(pl).kind != PlaneKind::Wall) continue;
      for (int b = 0; b < nb; ++b) {
        const std::size_t q = pl * nb + b;
        if (W.closed[q] && W.force[q].dot(m_->plane(pl).n) < 0) W.closed[q] = 0;
      }
    }
    // close the open ones that a particle touches while approaching (the
    // ghosts' sources are the particles near a plane)
    for (std::size_t g = 0; g < src.size(); ++g) {
      const auto& pl = m_->plane(plane_of[g]);
      if (pl.kind != PlaneKind::Wall) continue;
      const int i = src[g];
      unsigned char& closed = W.closed[plane_of[g] * nb + P.body[i]];
      if (closed) continue;
      const Real d = (P.x[i] - pl.point).dot(pl.n);
      const Real touch = (1.0 + 1e-6) * 0.5 * P.h[i] / hdx_;
      if (d <= touch && P.v[i].dot(pl.n) < 0) closed = 1;
    }
    if (!assigned) ctx.active.assign(ctx.pairs.slots(), 1);
    next_cut_.clear();
    ctx.pairs.for_each_far([&](std::size_t k, const Pair<D>& pr) {  // serial: the map is shared
      if (static_cast<std::size_t>(pr.j) < owned) return;
      const std::size_t g = pr.j - owned;
      const int pli = plane_of[g];
      const auto& pl = m_->plane(pli);
      if (pl.kind != PlaneKind::Wall) return;
      const int i = pr.i, s = src[g];
      const unsigned char closed = W.closed[pli * nb + P.body[i]];
      if (P.body[i] != P.body[s]) {
        ctx.active[k] = ctx.active[k] && closed && W.closed[pli * nb + P.body[s]];
        return;
      }
      // the pair in canonical order: owned a with the ghost of owned b
      const int a = std::min(i, s), b = std::max(i, s);
      const Vec xb = P.x[b] - 2.0 * (P.x[b] - pl.point).dot(pl.n) * pl.n;
      const Vec vb = pl.no_slip ? Vec(-P.v[b]) : Vec(pl.M * P.v[b]);
      const Vec xab = P.x[a] - xb;
      const Real r2 = xab.squaredNorm();
      const std::array<int, 3> key{a, b, pli};
      const auto it = W.cut.find(key);
      bool on;
      if (it != W.cut.end()) {
        on = closed && r2 <= it->second;
        if (!on) next_cut_.emplace(key, it->second);
      } else {
        const bool receding = (P.v[a] - vb).dot(xab) > 0;
        on = closed && !(receding && pulls(weight(a), weight(b), pl.M, xab));
        if (!on) next_cut_.emplace(key, r2);
      }
      ctx.active[k] = on;
    });
    W.cut.swap(next_cut_);  // pairs that left the support (or the ghost set) are forgotten
  }

 private:
  // The pair's stress force pulls a towards the ghost of b:
  // x . (w_a + M w_b M) . x > 0 (the ghost's stress is the mirrored one).
  static bool pulls(const Mat& wa, const Mat& wb, const Mat& M, const Vec& x) {
    const Mat w = wa + M * wb * M;
    return x.dot(w * x) > 0;
  }

  std::shared_ptr<const MirrorGhosts<D>> m_;
  Real hdx_;
  WallCutPairs next_cut_;
};

}  // namespace sphlua
