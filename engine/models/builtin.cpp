// The models sphlua ships, one registration line each. A new equation of
// state is a file under materials/eos/ and a line here; a strength model
// likewise under materials/strength/; an optional pass its own files and a
// line in builtin_passes() (or register_pass() from a host).
#include "materials/eos.hpp"
#include "materials/strength/elastic.hpp"
#include "materials/strength/johnson_cook.hpp"
#include "materials/strength/von_mises.hpp"
#include "models/model_entries.hpp"

namespace sphlua {

std::vector<EosModel> builtin_eos() {
  return {
      eos_entry<LinearEos>(),
      eos_entry<MieGrueneisenEos>(),
      eos_entry<TaitEos>(),
      eos_entry<IdealGasEos>(),
  };
}

std::vector<StrengthModel> builtin_strength() {
  StrengthModel none;
  none.kind = "none";
  none.title = "none (hydrodynamic)";
  none.summary = "no deviatoric stress: a fluid";
  none.density = std::nullopt;  // a fluid's, gas or liquid: any
  none.shear_wave_speed = std::nullopt;
  return {
      none,
      strength_entry<ElasticStrength>(),
      strength_entry<VonMisesStrength>(),
      strength_entry<JohnsonCookStrength>(),
  };
}

std::vector<PassModel> builtin_passes() { return {}; }

}  // namespace sphlua
