// von Mises plasticity: radial return onto sqrt(3 J2) = Y + H eps_p
// (perfectly plastic for H = 0, linear isotropic hardening otherwise).
#pragma once
#include <vector>

#include "materials/strength.hpp"
#include "models/parameters.hpp"

namespace sphlua {

struct VonMisesStrength {
  static constexpr const char* kind = "von-mises";
  static constexpr const char* title = "von Mises";
  static constexpr const char* summary = "radial return onto the von Mises yield surface, linear hardening";
  static std::vector<ParamSpec> params() {
    return {plausible(positive("mu", "Pa", "shear modulus"), kShearModulus),
            plausible(positive("yield", "Pa", "initial yield stress"), kYieldStress),
            non_negative("hardening", "Pa", "linear isotropic hardening modulus H: Y = yield + H eps_p", 0.0)};
  }
  template <class Use>
  static void yield_model(const ModelParams& p, Use&& use) {
    if (p.number("hardening") == 0.0) use(PerfectPlasticity{p.number("yield")});
    else use(LinearHardening{p.number("yield"), p.number("hardening")});
  }
};

}  // namespace sphlua
