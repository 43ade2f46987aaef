// The point passes of a material, for one dimension, SPHLUA_DIM: this file
// is compiled once per dimension (engine/CMakeLists.txt). The material's
// models come from the registry (models/registry.hpp), whose entries made
// their passes with the model as a template argument, so the particle loops
// have no switch on the model.
#include "models/registry.hpp"
#include "pipeline/compiled_effects.hpp"
#include "pipeline/pass_factories.hpp"

namespace sphlua {

template <int D>
void add_material_passes(Pipeline<D>& pipe, const MaterialSpec& mat, const std::vector<int>& idx, bool plane_stress) {
  const EosModel& eos = *find_eos(mat.eos.kind);
  const StrengthModel& strength = *find_strength(mat.strength.kind);
  MaterialPassArgs a{mat.name, &mat.strength.params, mat.rho0, 0.0, idx, plane_stress};
  if (mat.strength.any()) {
    a.mu = mat.strength.params.number("mu");
    if constexpr (effect_compiled(Effect::Strength))
      if (auto make = pass_for<D>(strength)) pipe.add(make(a));
  }
  a.params = &mat.eos.params;
  pipe.add(pass_for<D>(eos)(a));
}

template void add_material_passes<SPHLUA_DIM>(Pipeline<SPHLUA_DIM>&, const MaterialSpec&, const std::vector<int>&, bool);

}  // namespace sphlua
