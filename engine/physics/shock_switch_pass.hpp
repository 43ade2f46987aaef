// The shock switch of the AV (docs/contact.md): per particle
//   alpha_i = alpha f_i,   f_i = xi_i / (xi_i + xi_0),   xi_i = max(-div v_i, 0) h_i / c_i
// (physics/shock_indicator.hpp), so Pi_ij carries (f_i + f_j)/2 (through
// alpha_ij and beta_ij in the per-particle-alpha path of the AV term,
// physics/artificial_viscosity.hpp). A shock keeps its viscosity; a slow
// contact or an elastic wave, whose compression is a small fraction of a
// shock's, loses nearly all of it: on an elastic sphere dropped on a wall at
// 2 m/s the constant AV turned half of the kinetic energy into heat over
// the contact, on the pairs between the particles near the wall and their
// mirror images, which approach each other at twice the impact speed.
// Reads: drho, rho, h, c. Writes: alpha_av.
#pragma once
#include <string>

#include "parallel/pair_loop.hpp"
#include "physics/shock_indicator.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D>
class ShockSwitchPass final : public Pass<D> {
 public:
  ShockSwitchPass(Real alpha, Real xi0) : alpha_(alpha), xi0_(xi0) {}
  std::string name() const override { return "shock_switch"; }
  Stage stage() const override { return Stage::Constitutive; }
  std::string terms() const override {
    return "shock switch: alpha_i = " + std::to_string(alpha_) + " xi / (xi + " + std::to_string(xi0_) +
           "), xi = max(-div v, 0) h / c";
  }
  void run(StepContext<D>& ctx) override {
    auto& P = ctx.P;
    for_each_particle(P.owned, [&](std::size_t i) {
      P.alpha_av[i] = alpha_ * shock_weight(P.drho[i], P.rho[i], P.h[i], P.c[i], xi0_);
    });
  }

 private:
  Real alpha_, xi0_;
};

}  // namespace sphlua
