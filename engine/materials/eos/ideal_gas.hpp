// Ideal gas: P = (gamma - 1) rho e, isentropic c^2 = gamma P / rho. A gas
// has no strength.
#pragma once
#include <algorithm>
#include <optional>
#include <vector>

#include "materials/eos/eos_state.hpp"
#include "models/parameters.hpp"

namespace sphlua {

struct IdealGasEos {
  static constexpr const char* kind = "ideal-gas";
  static constexpr const char* title = "ideal gas";
  static constexpr const char* summary = "P = (gamma - 1) rho e";
  static constexpr bool takes_strength = false;
  static std::vector<ParamSpec> params() { return {above(1.0, "gamma", "-", "ratio of specific heats")}; }
  IdealGasEos(const ModelParams& p, Real /*rho0*/) : gamma(p.number("gamma")) {}
  explicit IdealGasEos(Real gamma_) : gamma(gamma_) {}

  Real gamma;
  EosState operator()(Real rho, Real e) const {
    const Real p = (gamma - 1.0) * rho * std::max(e, 0.0);
    return {p, std::max(gamma * p / rho, 1e-30)};
  }
  std::optional<Real> energy_for_pressure(Real rho, Real p) const { return p / ((gamma - 1.0) * rho); }
};

}  // namespace sphlua
