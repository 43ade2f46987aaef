// Mie-Grueneisen with a linear-Hugoniot fit (seed eqs. 7-12):
//   eta = rho/rho0 - 1, P_H = a0 eta + b0 eta^2 + c0 eta^3 (eta > 0),
//   a0 eta (eta < 0, default) or a0 eta^3 (the seed's printed form, "cubic"),
//   P = (1 - Gamma eta / 2) P_H + Gamma rho e,
// a0 = rho0 C^2, b0 = a0 (1 + 2 (S - 1)), c0 = a0 (2 (S - 1) + 3 (S - 1)^2).
#pragma once
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "materials/eos/eos_state.hpp"
#include "models/parameters.hpp"

namespace sphlua {

struct MieGrueneisenEos {
  static constexpr const char* kind = "mie-grueneisen";
  static constexpr const char* title = "Mie-Grueneisen";
  static constexpr const char* summary = "shock Hugoniot U_s = C + S u_p with a Grueneisen thermal term";
  static std::vector<ParamSpec> params() {
    return {plausible(positive("C", "m/s", "bulk sound speed (Hugoniot intercept)"),
                      {1e2, 3e4, 5e3, "any solid's or liquid's bulk sound speed"}),
            non_negative("S", "-", "Hugoniot slope"),
            non_negative("Gamma", "-", "Grueneisen coefficient"),
            one_of("tension", "tensile branch: a0 eta (linear, Libersky et al. 1993) or a0 eta^3 (the seed paper's)",
                   {"linear", "cubic"})};
  }
  MieGrueneisenEos(const ModelParams& p, Real rho0_)
      : rho0(rho0_), C(p.number("C")), S(p.number("S")), Gamma(p.number("Gamma")),
        cubic_tension(p.word("tension") == "cubic") {}
  MieGrueneisenEos(Real rho0_, Real C_, Real S_, Real Gamma_, bool cubic = false)
      : rho0(rho0_), C(C_), S(S_), Gamma(Gamma_), cubic_tension(cubic) {}

  Real rho0, C, S, Gamma;
  bool cubic_tension = false;
  Real a0() const { return rho0 * C * C; }
  Real b0() const { return a0() * (1.0 + 2.0 * (S - 1.0)); }
  Real c0() const { return a0() * (2.0 * (S - 1.0) + 3.0 * (S - 1.0) * (S - 1.0)); }

  // The cold (Hugoniot) part P_H and dP_H/deta.
  void hugoniot(Real eta, Real& pH, Real& dpH) const {
    const Real A = a0(), B = b0(), Cc = c0();
    if (eta > 0) {
      pH = eta * (A + eta * (B + eta * Cc));
      dpH = A + eta * (2.0 * B + 3.0 * eta * Cc);
    } else if (cubic_tension) {
      pH = A * eta * eta * eta;
      dpH = 3.0 * A * eta * eta;
    } else {
      pH = A * eta;
      dpH = A;
    }
  }

  EosState operator()(Real rho, Real e) const {
    const Real eta = rho / rho0 - 1.0;
    Real pH, dpH;
    hugoniot(eta, pH, dpH);
    const Real p = (1.0 - 0.5 * Gamma * eta) * pH + Gamma * rho * e;
    // dP/drho at constant e, then the isentropic one: + (P / rho^2) dP/de
    const Real dpdrho_e = ((1.0 - 0.5 * Gamma * eta) * dpH - 0.5 * Gamma * pH) / rho0 + Gamma * e;
    const Real dpdrho_s = dpdrho_e + p * Gamma / rho;
    // Deep tension can drive dP/drho below zero; the time step and the
    // viscosity still need a real speed, so floor it at a fraction of C^2.
    return {p, std::max(dpdrho_s, 0.01 * C * C)};
  }

  std::optional<Real> energy_for_pressure(Real rho, Real p) const {
    if (!(Gamma > 0)) return std::nullopt;  // no thermal term: P does not depend on e
    const Real eta = rho / rho0 - 1.0;
    Real pH, dpH;
    hugoniot(eta, pH, dpH);
    return (p - (1.0 - 0.5 * Gamma * eta) * pH) / (Gamma * rho);
  }
};

}  // namespace sphlua
