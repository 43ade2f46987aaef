// Elastic strength: the deviatoric stress follows the Jaumann rate with
// shear modulus mu and never yields (physics/constitutive_pass.hpp).
#pragma once
#include <vector>

#include "materials/strength.hpp"
#include "models/parameters.hpp"

namespace sphlua {

struct ElasticStrength {
  static constexpr const char* kind = "elastic";
  static constexpr const char* title = "elastic";
  static constexpr const char* summary = "Jaumann-rate deviatoric stress, no yield";
  static std::vector<ParamSpec> params() { return {plausible(positive("mu", "Pa", "shear modulus"), kShearModulus)}; }
  // use(yield model) with the model's yield model (materials/strength.hpp).
  template <class Use>
  static void yield_model(const ModelParams&, Use&& use) {
    use(NoYield{});
  }
};

}  // namespace sphlua
