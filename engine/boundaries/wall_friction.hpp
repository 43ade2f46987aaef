// Coulomb friction on rigid wall planes (docs/formulation.md 9), option per plane.
// The mirror ghosts give each particle near a wall the normal force the
// wall exerts on it, N_i = n . sum_g m_i m_g f_ig over its pairs with that
// plane's ghosts (f_ig recomputed by the momentum pass's pair_force() on
// the same pairs and state, so bitwise its force: stress, AV and artificial
// stress; the pair forces are not stored). Friction adds a tangential force opposing the sliding
// that is at most mu N_i (slip) and otherwise just what holds the particle
// (stick):
//   v*  = v_t + dt a_t              the tangential velocity the force would give over a step
//   a_f = - min(mu N_i / m_i, |v*| / dt) v* / |v*|
// with v_t, a_t the tangential parts of the velocity and of the acceleration
// from everything else (at t = 0, dt = 0: the sliding direction, or the
// static force). The step dt, not dt/2: the leapfrog applies a_f in the
// half kick that ends this step and the one that starts the next, so
// stopping v_t within dt brings the next half-step velocity to rest; a cap at
// dt/2 stops the full-step velocity instead and leaves the half-step one
// flipping sign every step while stuck. The total over a face is mu times
// the load when it slips.
// The wall is at rest and rigid, so the kinetic energy friction removes,
// -m_i a_f . v_i, is heat of the sliding particle: it is added to its energy
// rate (total energy stays conserved to the integrator's accuracy) and kept
// per particle as friction_power [W] for reports.
// Runs last, after momentum, body force and the correction.
// Reads: stress_weight, pairs (ghost pairs), v, a, m, h, rho, c, (R, alpha_av), ghost sources/planes.
// Writes: a, de, friction_power.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "boundaries/mirror_planes.hpp"
#include "physics/momentum_pass.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

// Fl: the momentum pass's flags (kMomentumBits), whose force it recomputes.
template <int D, PairFlags Fl>
class WallFrictionPass final : public Pass<D> {
 public:
  using Vec = typename Dim<D>::Vec;
  WallFrictionPass(std::shared_ptr<const MirrorGhosts<D>> m, ViscosityParams av, ArtificialStressWeight<D> asw)
      : m_(std::move(m)), av_(av), asw_(asw) {}
  std::string name() const override { return "wall_friction"; }
  Stage stage() const override { return Stage::Correction; }
  std::string terms() const override {
    std::string t = "Coulomb friction, tangential force <= mu x the wall's normal force on each particle (mu:";
    for (std::size_t k = 0; k < m_->planes(); ++k) t += " " + std::to_string(m_->plane(k).friction);
    return t + "), heat into e";
  }

  void run(StepContext<D>& ctx) override {
    auto& P = ctx.P;
    const std::size_t n = P.owned, np = m_->planes();
    wall_.assign(np * n, Vec::Zero());
    const auto& plane_of = m_->source_planes();
    const Real eta2 = av_.eta * av_.eta;
    // Ghost pairs are far pairs (pair_list.hpp): the owned particle comes first.
    ctx.pairs.for_each_far([&](std::size_t, const Pair<D>& pr) {
      const std::size_t i = pr.i, j = pr.j;
      if (i >= n && j >= n) return;
      if (i < n && j < n) return;
      const std::size_t own = i < n ? i : j, ghost = i < n ? j : i;
      const Real sign = i < n ? 1.0 : -1.0;  // force on pr.i is +m_i m_j f, on pr.j it is -
      const std::size_t pl = static_cast<std::size_t>(plane_of[ghost - n]);
      const Vec g = pr.F * pr.xij;
      const PairForce<D> pf =
          pair_force<D, Fl>(P, ctx.stress_weight, P.v, pr, g, av_, asw_, eta2);
      wall_[pl * n + own] += (sign * P.m[i] * P.m[j]) * pf.f;
    });
    const Real tau = ctx.dt;
    for (std::size_t i = 0; i < n; ++i) P.friction_power[i] = 0.0;
    for (std::size_t pl = 0; pl < np; ++pl) {
      const auto& plane = m_->plane(pl);
      if (plane.friction <= 0) continue;
      for (std::size_t i = 0; i < n; ++i) {
        if (P.fixed[i]) continue;
        const Real N = wall_[pl * n + i].dot(plane.n);
        if (!(N > 0)) continue;  // the wall holds no one in tension
        const Vec vt = P.v[i] - P.v[i].dot(plane.n) * plane.n;
        const Vec at = P.a[i] - P.a[i].dot(plane.n) * plane.n;
        Vec dir;
        Real cap;
        if (tau > 0) {
          const Vec vs = vt + tau * at;
          cap = vs.norm() / tau;
          dir = vs;
        } else if (vt.squaredNorm() > 0) {
          cap = std::numeric_limits<Real>::infinity();
          dir = vt;
        } else {
          cap = at.norm();
          dir = at;
        }
        const Real len = dir.norm();
        if (!(len > 0)) continue;
        const Real mag = std::min(plane.friction * N / P.m[i], cap);
        const Vec af = (-mag / len) * dir;
        P.a[i] += af;
        const Real heat = -af.dot(P.v[i]);
        P.de[i] += heat;
        P.friction_power[i] += P.m[i] * heat;
      }
    }
  }

 private:
  std::shared_ptr<const MirrorGhosts<D>> m_;
  ViscosityParams av_;
  ArtificialStressWeight<D> asw_;
  std::vector<Vec> wall_;
};

}  // namespace sphlua
