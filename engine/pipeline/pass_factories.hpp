// The passes the pipeline builder (pipeline/build_pipeline.cpp) assembles,
// made by factories. The variants of each pass family are instantiated in
// that family's own translation unit (physics/*_pass.cpp and the others
// below), compiled once per dimension (engine/CMakeLists.txt): the builder
// sees no pass template, the units build in parallel, and editing the
// builder, the engine or a binding recompiles no pair loop.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "api/scene.hpp"
#include "pipeline/pair_flags.hpp"
#include "pipeline/pass.hpp"
#include "physics/artificial_stress_weight.hpp"
#include "physics/artificial_viscosity.hpp"

namespace sphlua {

template <int D>
class MirrorGhosts;

// What the pair passes take besides their flags.
struct PairPassOptions {
  ViscosityParams av;
  Real art_stress_w_dx = 1.0;  // W(dx, h) h^D of the kernel (physics/artificial_stress_weight.hpp)
  Real art_stress_n = 4.0;
  Real xsph_eps = 0.0;
  Real hdx = 1.3;
  bool contact = false;    // compression-only contact between bodies
  bool walls = false;      // compression-only walls (boundaries/wall_contact.hpp)
  bool multibody = false;  // forces between bodies are summed per body
  // Whether the far rows skip the pairs a compression-only contact made
  // inactive (ctx.active): between bodies, with a wall's ghosts.
  bool activity() const { return contact || walls; }
  template <int D>
  ArtificialStressWeight<D> art_stress_weight() const {
    return {art_stress_w_dx, art_stress_n};
  }
};

template <int D>
std::unique_ptr<Pass<D>> make_neighbour_pass(bool wendland, Real skin, bool fill_store);
// The leapfrog's work of the old forces (XSPH fused when flags.xsph).
template <int D>
std::unique_ptr<Pass<D>> make_work_pass(const PairFlags& flags, const PairPassOptions& o);
// walls: the mirror, when some plane is a compression-only wall (else null).
template <int D>
std::unique_ptr<Pass<D>> make_continuity_pass(const PairFlags& flags, const PairPassOptions& o,
                                              std::shared_ptr<const MirrorGhosts<D>> walls);
template <int D>
std::unique_ptr<Pass<D>> make_momentum_pass(const PairFlags& flags, const PairPassOptions& o);
// mirror: the planes' ghosts, when the scene has planes (else null).
template <int D>
std::unique_ptr<Pass<D>> make_correction_pass(CorrectionForm form, Real lambda, bool contact, bool limited,
                                              std::shared_ptr<const MirrorGhosts<D>> mirror);
template <int D>
std::unique_ptr<Pass<D>> make_wall_friction_pass(const PairFlags& flags, const PairPassOptions& o,
                                                 std::shared_ptr<const MirrorGhosts<D>> mirror);
// The point passes of one material (its strength model, then its EOS) over
// the particles idx.
template <int D>
void add_material_passes(Pipeline<D>& pipe, const MaterialSpec& mat, const std::vector<int>& idx, bool plane_stress);

}  // namespace sphlua
