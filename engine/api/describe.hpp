// The human-readable scene of --dry-run and the run log: bodies, materials,
// effects, the pipeline's passes and their terms, fields and notes. Plain
// data in, text out: no template, so editing the text recompiles one file.
#pragma once
#include <string>
#include <vector>

#include "api/scene.hpp"
#include "particles/particles.hpp"
#include "pipeline/stage.hpp"

namespace sphlua {

struct PassLine {
  Stage stage;
  std::string name, terms;
};

struct SceneDescription {
  const SceneSpec* scene = nullptr;
  int dim = 0;
  long particles = 0;
  FieldSet fields;
  std::vector<long> body_particles;  // per body
  std::vector<PassLine> passes;      // in pipeline order
  std::vector<std::string> allocated, notes;
};

std::string describe_scene(const SceneDescription& d);

}  // namespace sphlua
