// Pair pass 2 (formulation.md 3, 5 and 11.5), at the new positions and
// pressures, with the half-step velocity:
//   dv_i/dt  = sum_j m_j (sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I) . grad_i W_ij
//   (with the volume-form continuity, Volume: (sigma_i + sigma_j)/(rho_i rho_j), see stress.hpp)
//   de_new_i = - sum_j m_j v_ij . (sigma_i/rho_i^2) . grad_i W_ij  +  1/2 sum_j m_j Pi_ij v_ij . grad_i W_ij
// The energy rate is the work of exactly these forces, each particle booked
// with its own stress (for sigma = -P I: de_i = (P_i/rho_i^2) drho_i/dt, the
// thermodynamically consistent split); the sum over particles is the same as
// the half-and-half split of formulation.md 3 (so total energy is exact the
// same way), but a particle no longer receives half of a neighbour's work:
// at a shock front that half drove the cold side's e to -6e9 J/kg and the
// Mie-Grueneisen pressure to -5e15 Pa (P7 at 6 km/s, dx = 0.1 mm: a NaN
// after 298 steps). AV and artificial stress stay split half and half. The
// deviatoric part replaces (1/rho) S : epsdot, which does not mirror the
// momentum equation and so drifts (1.7e-3 in 200 steps of an elastic 2-D
// impact with AV off).
// and, when viscosity is on (Monaghan & Gingold 1983), the AV parts kept apart:
//   Pi_ij    = (-alpha cbar mu_ij + beta mu_ij^2) / rhobar  for v_ij . x_ij < 0
//   mu_ij    = h_ij v_ij . x_ij / (r_ij^2 + eta^2 h_ij^2)
//   a_av_i   = - sum_j m_j Pi_ij grad_i W_ij
//   de_av_i  = 1/2 sum_j m_j Pi_ij v_ij . grad_i W_ij
// a = pressure/stress part + a_av; de_new includes the AV work. With several bodies, the force
// that each body receives from the others is summed too (contact diagnostics).
// The pair force f_ij (per unit masses: m_i a_i gets m_i m_j f_ij) is kept per
// pair for the work pass of the next step.
// Reads: x, v, m, rho, p, c, h, (S), body, (active). Writes: a, de_new, de,
// pair_force, pair_force_split, (a_av, de_av, mu_max), body_force.
#pragma once
#include <cmath>

#include "physics/stress.hpp"
#include "parallel/pair_loop.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

struct ViscosityParams {
  Real alpha = 1.0, beta = 1.0, eta = 0.1;
};

// Artificial stress weight f_ij^n = (W_ij / W(dx_ij, h_ij))^n with
// dx_ij = h_ij / hdx, so W(dx_ij, h_ij) = w_dx / h_ij^D for the constant
// w_dx = W(1/hdx, 1). Kernel-independent given w_dx.
template <int D>
struct ArtificialStressWeight {
  Real w_dx = 1.0, n = 4.0;
  Real operator()(Real W, Real hij) const {
    Real hd = hij;
    for (int k = 1; k < D; ++k) hd *= hij;
    const Real q = W * hd / w_dx;
    if (n == 4.0) { const Real q2 = q * q; return q2 * q2; }
    return std::pow(q, n);
  }
};

template <int D, bool AV, bool Strength, bool ArtStress, bool Contact, bool MultiBody, bool Switch = false,
          bool Volume = false>
class MomentumPass final : public Pass<D> {
 public:
  MomentumPass(ViscosityParams av, ArtificialStressWeight<D> asw) : av_(av), asw_(asw) {}
  std::string name() const override { return "momentum"; }
  Stage stage() const override { return Stage::Pair2; }
  std::string terms() const override {
    std::string t = Strength ? "momentum (pressure + deviatoric stress)" : "momentum (pressure)";
    if (Volume) t += " in the volume form (sigma_i + sigma_j)/(rho_i rho_j)";
    t += Strength ? ", work of pressure and deviatoric stress" : ", pressure work";
    if (ArtStress) t += ", artificial stress (R_i + R_j) f_ij^n";
    if (AV) t += Switch ? ", Monaghan AV with per-particle alpha (Morris-Monaghan switch; a_av, de_av kept separately)"
                        : ", Monaghan AV (a_av, de_av kept separately)";
    if (MultiBody) t += ", inter-body force";
    return t;
  }

  void run(StepContext<D>& ctx) override {
    using Vec = typename Dim<D>::Vec;
    auto& P = ctx.P;
    const std::size_t n = P.size();
    sr2_.resize(n);
    for_each_particle(n, [&](std::size_t i) {
      P.a[i].setZero();
      P.de_new[i] = 0.0;
      P.de[i] = 0.0;
      sr2_[i] = stress_weight<D, Strength, Volume>(P, static_cast<int>(i));
      if constexpr (AV) { P.a_av[i].setZero(); P.de_av[i] = 0.0; P.mu_max[i] = 0.0; }
    });
    if constexpr (MultiBody) {
      for (auto& f : ctx.body_force) f.setZero();
      for (auto& f : ctx.body_pair_force) f.setZero();
    }
    const Real eta2 = av_.eta * av_.eta;
    ctx.pair_force.resize(ctx.pairs.size());
    ctx.pair_force_split.resize(ctx.pairs.size());

    // Pairs between bodies are far pairs (pair_list.hpp), run serially: the
    // per-body force sums below need no lock.
    for_each_pair(ctx.pairs, [&](std::size_t k, const Pair<D>& pr) {
      if constexpr (Contact) if (!ctx.active[k]) { ctx.pair_force[k].setZero(); ctx.pair_force_split[k].setZero(); return; }
      const int i = pr.i, j = pr.j;
      const Vec g = pr.F * pr.xij;
      const Vec vij = P.v[i] - P.v[j];
      const Real vdw = vij.dot(g);
      const Real scale = pair_stress_scale<D, Volume>(P, i, j);
      const Vec fi = scale * (sr2_[i] * g), fj = scale * (sr2_[j] * g);  // each particle's own stress
      Vec f = fi + fj;  // per unit neighbour mass
      Vec fshared = Vec::Zero();  // the terms whose work is split half and half
      if constexpr (ArtStress) {
        fshared = (asw_(pr.W, 0.5 * (P.h[i] + P.h[j])) * (P.R[i] + P.R[j])) * g;
        f += fshared;
      }
      if constexpr (AV) {
        const Real vx = vij.dot(pr.xij);
        if (vx < 0) {
          const Real hij = 0.5 * (P.h[i] + P.h[j]);
          const Real mu = hij * vx / (pr.xij.squaredNorm() + eta2 * hij * hij);
          const Real cbar = 0.5 * (P.c[i] + P.c[j]);
          const Real rhobar = 0.5 * (P.rho[i] + P.rho[j]);
          Real alpha = av_.alpha, beta = av_.beta;
          if constexpr (Switch) {
            alpha = 0.5 * (P.alpha_av[i] + P.alpha_av[j]);
            beta = av_.beta * alpha / av_.alpha;
          }
          const Real Pi = (-alpha * cbar * mu + beta * mu * mu) / rhobar;
          const Vec fa = -Pi * g;
          P.a_av[i] += P.m[j] * fa;
          P.a_av[j] -= P.m[i] * fa;
          const Real ea = 0.5 * Pi * vdw;
          P.de_av[i] += P.m[j] * ea;
          P.de_av[j] += P.m[i] * ea;
          P.mu_max[i] = std::max(P.mu_max[i], -mu);
          P.mu_max[j] = std::max(P.mu_max[j], -mu);
          f += fa;
          fshared += fa;
        }
      }
      ctx.pair_force[k] = f;
      ctx.pair_force_split[k] = fi - fj;
      P.a[i] += P.m[j] * f;
      P.a[j] -= P.m[i] * f;
      const Real pw = -0.5 * vij.dot(fshared);
      P.de_new[i] += P.m[j] * (pw - vij.dot(fi));
      P.de_new[j] += P.m[i] * (pw - vij.dot(fj));
      if constexpr (MultiBody) {
        if (P.body[i] != P.body[j]) {
          const Vec fij = P.m[i] * P.m[j] * f;
          const int bi = P.body[i], bj = P.body[j];
          ctx.body_force[bi] += fij;
          ctx.body_force[bj] -= fij;
          ctx.body_pair_force[bi * ctx.bodies + bj] += fij;
          ctx.body_pair_force[bj * ctx.bodies + bi] -= fij;
        }
      }
    });
  }

 private:
  ViscosityParams av_;
  ArtificialStressWeight<D> asw_;
  std::vector<typename Dim<D>::Mat> sr2_;
};

}  // namespace sphlua
