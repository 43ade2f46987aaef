// The effects a scene calls for, decided once from the scene (and checked:
// a combination no pass can run is refused with the option at fault). The
// particle fields to allocate and the pipeline's passes both follow from it.
#pragma once
#include <string>
#include <vector>

#include "api/scene.hpp"
#include "particles/particles.hpp"
#include "pipeline/pair_flags.hpp"

namespace sphlua {

struct SceneEffects {
  FieldSet fields;        // the per-particle fields the effects own
  PairFlags pair;         // momentum, work and friction passes
  PairFlags continuity;   // the continuity pass (its volume form applies with one body too)
  bool multibody = false;
  bool contact = false;   // compression-only contact between bodies
  bool leapfrog = true;
  std::vector<std::string> notes;  // remarks for describe()
};

// Throws SceneError naming the option of a combination the engine cannot
// run, or of an effect this build was compiled without.
SceneEffects scene_effects(const SceneSpec& scene, int dim);

}  // namespace sphlua
