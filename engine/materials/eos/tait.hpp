// Tait (weakly compressible liquids): P = B ((rho/rho0)^gamma - 1),
// B = rho0 c0^2 / gamma (gamma = 1: the stiffened-gas / isothermal
// P = c0^2 (rho - rho0)); independent of e.
#pragma once
#include <cmath>
#include <optional>
#include <vector>

#include "materials/eos/eos_state.hpp"
#include "models/parameters.hpp"

namespace sphlua {

struct TaitEos {
  static constexpr const char* kind = "tait";
  static constexpr const char* title = "Tait";
  static constexpr const char* summary = "P = rho0 c0^2 / gamma ((rho/rho0)^gamma - 1), independent of e";
  static std::vector<ParamSpec> params() {
    return {positive("c0", "m/s", "reference sound speed"), at_least(1.0, "gamma", "-", "Tait exponent")};
  }
  TaitEos(const ModelParams& p, Real rho0_) : rho0(rho0_), c0(p.number("c0")), gamma(p.number("gamma")) {}
  TaitEos(Real rho0_, Real c0_, Real gamma_) : rho0(rho0_), c0(c0_), gamma(gamma_) {}

  Real rho0, c0, gamma;
  EosState operator()(Real rho, Real /*e*/) const {
    const Real B = rho0 * c0 * c0 / gamma;
    const Real r = rho / rho0;
    const Real rg = gamma == 1.0 ? r : std::pow(r, gamma);
    return {B * (rg - 1.0), c0 * c0 * rg / r};  // dP/drho = c0^2 (rho/rho0)^(gamma-1)
  }
  // p depends on rho alone: an initial pressure sets the density; none at
  // or below the cut-off -B (zero density).
  std::optional<Real> density_for_pressure(Real p) const {
    const Real B = rho0 * c0 * c0 / gamma;
    if (!(p > -B)) return std::nullopt;
    return rho0 * std::pow(1.0 + p / B, 1.0 / gamma);
  }
};

}  // namespace sphlua
