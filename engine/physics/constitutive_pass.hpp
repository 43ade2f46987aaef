// Point passes resolved once per material: the EOS (P, c) and, for materials
// with strength, the Jaumann stress update and the von Mises return (the
// deviatoric work enters e through the work and momentum passes). The
// material model is a template parameter here, so the particle loop has no
// switch on the model.
// Reads: rho, e, (L, S). Writes: p, c, (S, eps_p).
#pragma once
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "materials/eos/eos_state.hpp"
#include "materials/strength.hpp"
#include "parallel/pair_loop.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D, class EosT>
class EosPass final : public Pass<D> {
 public:
  // plane_stress: the EOS takes the 3-D density rho / (t/t0) (physics/plane_stress.hpp).
  EosPass(std::string material, EosT eos, Real mu, std::vector<int> idx, std::string kind, bool plane_stress = false)
      : material_(std::move(material)), eos_(eos), mu_(mu), idx_(std::move(idx)), kind_(std::move(kind)),
        plane_stress_(plane_stress) {}
  std::string name() const override { return "eos[" + material_ + "]"; }
  Stage stage() const override { return Stage::Eos; }
  std::string terms() const override {
    return kind_ + " EOS" + (plane_stress_ ? " of the 3-D density rho / thickness" : "") + ", sound speed " +
           (mu_ > 0 ? "sqrt((dP/drho) + 4 mu / (3 rho))" : "sqrt(dP/drho)");
  }
  void run(StepContext<D>& ctx) override {
    if (plane_stress_) evaluate<true>(ctx.P);
    else evaluate<false>(ctx.P);
  }

 private:
  std::string material_;
  EosT eos_;
  Real mu_;
  std::vector<int> idx_;
  std::string kind_;
  bool plane_stress_;

  template <bool Thin>
  void evaluate(Particles<D>& P) {
    const Real shear = 4.0 * mu_ / 3.0;
    for_each_particle(idx_.size(), [&](std::size_t q) {
      const int i = idx_[q];
      Real rho = P.rho[i];
      if constexpr (Thin) rho /= P.thickness[i];
      const EosState s = eos_(rho, P.e[i]);
      P.p[i] = s.p;
      P.c[i] = std::sqrt(s.dpdrho + shear / rho);
    });
  }
};

template <int D, class Yield>
class StrengthPass final : public Pass<D> {
 public:
  static constexpr bool plastic = !std::is_same_v<Yield, NoYield>;
  StrengthPass(std::string material, Real mu, Yield yield, std::vector<int> idx)
      : material_(std::move(material)), mu_(mu), yield_(yield), idx_(std::move(idx)) {}
  std::string name() const override { return "strength[" + material_ + "]"; }
  Stage stage() const override { return Stage::Constitutive; }
  std::string terms() const override {
    return std::string("Jaumann-rate deviatoric stress") + (plastic ? std::string(", radial return: ") + Yield::name : "");
  }
  void run(StepContext<D>& ctx) override {
    auto& P = ctx.P;
    const Real dt = ctx.dt;
    for_each_particle(idx_.size(), [&](std::size_t q) {
      const int i = idx_[q];
      const Mat3 L3 = embed<D>(P.L[i]);
      const Mat3& S0 = ctx.S_base ? (*ctx.S_base)[i] : P.S[i];
      Mat3 S1 = D < 3 ? jaumann_update_planar(S0, L3, mu_, dt) : jaumann_update(S0, L3, mu_, dt);
      if constexpr (plastic) {
        if (ctx.eps_p_base) P.eps_p[i] = (*ctx.eps_p_base)[i];
        // equivalent strain rate sqrt(2/3 D':D') for rate-dependent models
        const Mat3 Dd = deviator(0.5 * (L3 + L3.transpose()));
        const Real rate = std::sqrt(2.0 / 3.0 * (Dd.array() * Dd.array()).sum());
        const Real Y = yield_.yield(P.eps_p[i], rate, P.e[i]);
        P.eps_p[i] += radial_return(S1, mu_, Y, yield_.modulus());
      }
      P.S[i] = S1;
    });
  }

 private:
  std::string material_;
  Real mu_;
  Yield yield_;
  std::vector<int> idx_;
};

}  // namespace sphlua
