// How a scene becomes a pipeline: the passes its effects call for, in the
// stages of a force evaluation (pipeline/pass.hpp), each pass the variant for
// the scene's flags (pipeline/pair_flags.hpp). An effect that is off has no
// pass; a pass is made by its factory (pipeline/pass_factories.hpp).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "api/scene.hpp"
#include "particles/particles.hpp"
#include "pipeline/pass.hpp"
#include "pipeline/scene_effects.hpp"

namespace sphlua {

template <int D>
class MirrorGhosts;

template <int D>
struct BuiltPipeline {
  Pipeline<D> pipe;
  std::shared_ptr<MirrorGhosts<D>> mirror;  // null without planes
  bool store = false;                       // the passes keep per-pair values (neighbors/pair_store.hpp)
};

// P: the particles as built (their materials decide the point passes).
template <int D>
BuiltPipeline<D> build_pipeline(const SceneSpec& scene, const SceneEffects& fx, const Particles<D>& P);

}  // namespace sphlua
