// The pipeline builder for one dimension, SPHLUA_DIM: this file is compiled
// once per dimension (engine/CMakeLists.txt). The order of the add() calls
// within a stage is the order the passes run in.
#include "pipeline/build_pipeline.hpp"

#include "boundaries/mirror_planes.hpp"
#include "kernels/kernel_batch.hpp"
#include "models/registry.hpp"
#include "neighbors/pair_store.hpp"
#include "physics/artificial_stress.hpp"
#include "physics/av_switch_pass.hpp"
#include "physics/balsara_pass.hpp"
#include "physics/body_force_pass.hpp"
#include "physics/correction_limiter_pass.hpp"
#include "physics/correction_pass.hpp"
#include "physics/gradient_correction_pass.hpp"
#include "physics/shock_switch_pass.hpp"
#include "physics/smoothing_length_pass.hpp"
#include "physics/xsph_pass.hpp"
#include "pipeline/compiled_effects.hpp"
#include "pipeline/pass_factories.hpp"

namespace sphlua {

template <int D>
BuiltPipeline<D> build_pipeline(const SceneSpec& scene, const SceneEffects& fx, const Particles<D>& P) {
  BuiltPipeline<D> out;
  Pipeline<D>& pipe = out.pipe;
  const bool wendland = scene.kernel == KernelKind::WendlandC2;
  const Real support = wendland ? WendlandC2<D>::support : CubicSpline<D>::support;
  PairPassOptions o;
  o.av = {scene.viscosity.alpha, scene.viscosity.beta, scene.viscosity.eta};
  o.art_stress_w_dx = kernel_W<D>(wendland, 1.0 / scene.hdx, 1.0);
  o.art_stress_n = scene.artificial_stress.n;
  o.xsph_eps = scene.xsph.eps;
  o.hdx = scene.hdx;
  o.contact = fx.contact;
  o.walls = fx.walls;
  o.multibody = fx.multibody;

  if (!scene.planes.empty()) {
    out.mirror = std::make_shared<MirrorGhosts<D>>(scene.planes, support);
    pipe.add(std::make_unique<MirrorPass<D>>(out.mirror, MirrorHook::Velocity));
  }
  // The leapfrog books the work of the old forces on old pairs (Stage::Work);
  // the predictor-corrector has no such pass: each evaluation books its own.
  if (fx.leapfrog) pipe.add(make_work_pass<D>(fx.pair, o));
  // h from the density before the ghosts and the pair list read it
  if (P.fields.variable_h) pipe.add(std::make_unique<SmoothingLengthPass<D>>());
  if (out.mirror) pipe.add(std::make_unique<MirrorPass<D>>(out.mirror, MirrorHook::Rebuild));
  out.store = kStorePairs<D>;
  pipe.add(make_neighbour_pass<D>(wendland, scene.neighbour_skin, out.store));
  pipe.add(make_continuity_pass<D>(fx.continuity, o, fx.walls ? out.mirror : nullptr));
  if (scene.gradient_correction) pipe.add(std::make_unique<GradientCorrectionPass<D>>(o.activity()));
  // after the continuity pass, which decides the contact activity of this
  // evaluation's pairs (XSPH skips inactive pairs; before, it read the last
  // evaluation's activity, indexed for another pair list)
  if constexpr (effect_compiled(Effect::Xsph))
    if (P.fields.xsph && !fx.leapfrog) pipe.add(std::make_unique<XsphPass<D>>(scene.xsph.eps, Stage::Pair1));

  // Point passes: one set per material, each with its models as template arguments.
  for (std::size_t mi = 0; mi < scene.materials.size(); ++mi) {
    std::vector<int> idx;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.material[i] == static_cast<int>(mi)) idx.push_back(static_cast<int>(i));
    if (!idx.empty()) add_material_passes<D>(pipe, scene.materials[mi], idx, P.fields.plane_stress);
  }

  if constexpr (effect_compiled(Effect::ArtificialStress))
    if (P.fields.artificial_stress) pipe.add(std::make_unique<ArtificialStressPass<D>>(scene.artificial_stress.eps));
  // after the EOS (this evaluation's c), before the ghosts take their state
  if (P.fields.correction_limiter) pipe.add(std::make_unique<CorrectionLimiterPass<D>>(scene.correction.shock_xi));
  if (out.mirror) pipe.add(std::make_unique<MirrorPass<D>>(out.mirror, MirrorHook::State));
  if (P.fields.av_switch && scene.viscosity.av_switch == AvSwitch::MorrisMonaghan)
    pipe.add(std::make_unique<AvSwitchPass<D>>(scene.viscosity.alpha_min, scene.viscosity.alpha, scene.viscosity.decay));
  if (P.fields.av_switch && scene.viscosity.av_switch == AvSwitch::Shock)
    pipe.add(std::make_unique<ShockSwitchPass<D>>(scene.viscosity.alpha, scene.viscosity.shock_xi));
  if (P.fields.av_switch && scene.viscosity.av_switch == AvSwitch::Balsara) {
    if (P.fields.strength) pipe.add(std::make_unique<BalsaraPass<D, true>>(scene.viscosity.alpha));
    else pipe.add(std::make_unique<BalsaraPass<D, false>>(scene.viscosity.alpha));
  }
  pipe.add(make_momentum_pass<D>(fx.pair, o));

  typename Dim<D>::Vec g;
  for (int d = 0; d < D; ++d) g[d] = scene.gravity[d];
  if (g.squaredNorm() > 0) pipe.add(std::make_unique<BodyForcePass<D>>(g));

  if constexpr (effect_compiled(Effect::Correction)) {
    if (P.fields.correction) {
      if (out.mirror) pipe.add(std::make_unique<MirrorPass<D>>(out.mirror, MirrorHook::Viscosity));
      pipe.add(make_correction_pass<D>(scene.correction.form, scene.correction.lambda, o.activity(),
                                       P.fields.correction_limiter, out.mirror));
      if (scene.correction.form == CorrectionForm::Conservative && fx.leapfrog)
        pipe.add(std::make_unique<CorrectionWorkPass<D>>(scene.correction.lambda, P.fields.correction_limiter));
    }
  }
  // Friction last: it needs the wall's normal force (the momentum pass's pair
  // forces) and the tangential force of everything else.
  if constexpr (effect_compiled(Effect::Friction))
    if (P.fields.friction) pipe.add(make_wall_friction_pass<D>(fx.pair, o, out.mirror));
  // The optional passes of the registry (models/registry.hpp), each at the
  // end of its stage: the pipeline runs a stage's passes in the order added.
  for (const auto& spec : scene.passes) pipe.add(pass_for<D>(*find_pass(spec.name))(spec.params, scene));
  return out;
}

template BuiltPipeline<SPHLUA_DIM> build_pipeline<SPHLUA_DIM>(const SceneSpec&, const SceneEffects&,
                                                              const Particles<SPHLUA_DIM>&);

}  // namespace sphlua
