// P = K (rho/rho0 - 1)  (seed eq. 6): a solid or liquid of bulk modulus K,
// independent of e; c^2 = K / rho.
#pragma once
#include <optional>
#include <vector>

#include "materials/eos/eos_state.hpp"
#include "models/parameters.hpp"

namespace sphlua {

struct LinearEos {
  static constexpr const char* kind = "linear";
  static constexpr const char* title = "linear";
  static constexpr const char* summary = "P = K (rho/rho0 - 1), independent of e";
  static std::vector<ParamSpec> params() {
    return {plausible(positive("K", "Pa", "bulk modulus"), {1e4, 1e13, 5e10, "any solid's or liquid's bulk modulus"})};
  }
  LinearEos(const ModelParams& p, Real rho0_) : rho0(rho0_), K(p.number("K")) {}
  LinearEos(Real rho0_, Real K_) : rho0(rho0_), K(K_) {}

  Real rho0, K;
  EosState operator()(Real rho, Real /*e*/) const { return {K * (rho / rho0 - 1.0), K / rho}; }
  // p depends on rho alone: an initial pressure sets the density.
  std::optional<Real> density_for_pressure(Real p) const { return rho0 * (1.0 + p / K); }
};

}  // namespace sphlua
