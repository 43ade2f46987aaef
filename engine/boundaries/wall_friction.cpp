// Wall friction's variants for one dimension, SPHLUA_DIM: this file is
// compiled once per dimension (engine/CMakeLists.txt).
#include "boundaries/wall_friction.hpp"

#include "pipeline/pass_factories.hpp"

namespace sphlua {

template <int D>
std::unique_ptr<Pass<D>> make_wall_friction_pass(const PairFlags& flags, const PairPassOptions& o,
                                                 std::shared_ptr<const MirrorGhosts<D>> mirror) {
  return dispatch_pair_flags<kMomentumBits>(flags, [&]<PairFlags F>() -> std::unique_ptr<Pass<D>> {
    return std::make_unique<WallFrictionPass<D, F>>(mirror, o.av, o.art_stress_weight<D>());
  });
}

template std::unique_ptr<Pass<SPHLUA_DIM>> make_wall_friction_pass<SPHLUA_DIM>(
    const PairFlags&, const PairPassOptions&, std::shared_ptr<const MirrorGhosts<SPHLUA_DIM>>);

}  // namespace sphlua
