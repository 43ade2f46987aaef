// Morris & Monaghan (1997) time-dependent viscosity: per particle
//   d alpha_i/dt = -(alpha_i - alpha_min) / tau_i + max(-div v_i, 0) (alpha_max - alpha_i),
//   tau_i = h_i / (decay c_i),  div v_i = -(d rho_i/dt) / rho_i  (from pair pass 1).
// Integrated implicitly in the linear terms, so any dt keeps alpha in
// [alpha_min, alpha_max]. Particles start at alpha_max: an impact begins with
// a shock. Reads: drho, rho, h, c. Writes: alpha_av.
#pragma once
#include <algorithm>

#include "parallel/pair_loop.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D>
class AvSwitchPass final : public Pass<D> {
 public:
  AvSwitchPass(Real alpha_min, Real alpha_max, Real decay) : amin_(alpha_min), amax_(alpha_max), decay_(decay) {}
  std::string name() const override { return "av_switch"; }
  Stage stage() const override { return Stage::Constitutive; }
  std::string terms() const override {
    return "Morris-Monaghan AV switch: alpha in [" + std::to_string(amin_) + ", " + std::to_string(amax_) +
           "], decay " + std::to_string(decay_);
  }
  void run(StepContext<D>& ctx) override {
    auto& P = ctx.P;
    const Real dt = ctx.dt;
    for_each_particle(P.owned, [&](std::size_t i) {
      const Real rate = 1.0 / (P.h[i] / (decay_ * P.c[i]));
      const Real source = std::max(P.drho[i] / P.rho[i], 0.0);  // = max(-div v, 0)
      const Real a0 = ctx.alpha_base ? (*ctx.alpha_base)[i] : P.alpha_av[i];
      const Real a = (a0 + dt * (rate * amin_ + source * amax_)) / (1.0 + dt * (rate + source));
      P.alpha_av[i] = std::clamp(a, amin_, amax_);
    });
  }

 private:
  Real amin_, amax_, decay_;
};

}  // namespace sphlua
