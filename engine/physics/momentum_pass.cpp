// The momentum pass's variants for one dimension, SPHLUA_DIM: this file is
// compiled once per dimension (engine/CMakeLists.txt).
#include "physics/momentum_pass.hpp"

#include "pipeline/pass_factories.hpp"

namespace sphlua {

template <int D>
std::unique_ptr<Pass<D>> make_momentum_pass(const PairFlags& flags, const PairPassOptions& o) {
  return dispatch_pair_flags<kMomentumBits>(flags, [&]<PairFlags F>() -> std::unique_ptr<Pass<D>> {
    return std::make_unique<MomentumPass<D, F>>(o.av, o.art_stress_weight<D>(), o.contact, o.multibody);
  });
}

template std::unique_ptr<Pass<SPHLUA_DIM>> make_momentum_pass<SPHLUA_DIM>(const PairFlags&, const PairPassOptions&);

}  // namespace sphlua
