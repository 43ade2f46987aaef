// The point passes of a material, for one dimension, SPHLUA_DIM: this file
// is compiled once per dimension (engine/CMakeLists.txt). The material's
// models are template arguments of its passes, so their particle loops have
// no switch on the model.
#include "materials/model_names.hpp"
#include "physics/constitutive_pass.hpp"
#include "physics/plane_stress.hpp"
#include "pipeline/compiled_effects.hpp"
#include "pipeline/pass_factories.hpp"

namespace sphlua {

template <int D>
void add_material_passes(Pipeline<D>& pipe, const MaterialSpec& mat, const std::vector<int>& idx, bool plane_stress) {
  const Real mu = mat.strength.kind == StrengthKind::None ? 0.0 : mat.strength.mu;
  const auto& st = mat.strength;
  // The yield model is a template argument of the strength pass; plane
  // stress (2-D option) has its own pass that also solves d_zz.
  auto add_strength = [&](auto yield) {
    using Y = decltype(yield);
    if constexpr (effect_compiled(Effect::Strength)) {
      if constexpr (D == 2)
        if (plane_stress) { pipe.add(std::make_unique<PlaneStressPass<Y>>(mat.name, mu, yield, idx)); return; }
      pipe.add(std::make_unique<StrengthPass<D, Y>>(mat.name, mu, yield, idx));
    }
  };
  if (st.kind == StrengthKind::Elastic) add_strength(NoYield{});
  else if (st.kind == StrengthKind::VonMises && st.hardening == 0.0) add_strength(PerfectPlasticity{st.yield});
  else if (st.kind == StrengthKind::VonMises) add_strength(LinearHardening{st.yield, st.hardening});
  else if (st.kind == StrengthKind::JohnsonCook) {
    const auto& j = st.jc;
    add_strength(JohnsonCook{j.A, j.B, j.n, j.C, j.epsdot0, j.m, j.T_room, j.T_melt, j.cv});
  }
  std::visit([&](const auto& eos) {
    using E = std::decay_t<decltype(eos)>;
    pipe.add(std::make_unique<EosPass<D, E>>(mat.name, eos, mu, idx, eos_name(mat.eos.kind), plane_stress));
  }, make_eos(mat));
}

template void add_material_passes<SPHLUA_DIM>(Pipeline<SPHLUA_DIM>&, const MaterialSpec&, const std::vector<int>&, bool);

}  // namespace sphlua
