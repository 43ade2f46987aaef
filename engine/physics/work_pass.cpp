// The work pass's variants for one dimension, SPHLUA_DIM: this file is
// compiled once per dimension (engine/CMakeLists.txt).
#include "physics/work_pass.hpp"

#include "pipeline/pass_factories.hpp"

namespace sphlua {

template <int D>
std::unique_ptr<Pass<D>> make_work_pass(const PairFlags& flags, const PairPassOptions& o) {
  return dispatch_pair_flags<kWorkBits>(flags, [&]<PairFlags F>() -> std::unique_ptr<Pass<D>> {
    return std::make_unique<WorkPass<D, F>>(o.av, o.art_stress_weight<D>(), o.xsph_eps, o.contact);
  });
}

template std::unique_ptr<Pass<SPHLUA_DIM>> make_work_pass<SPHLUA_DIM>(const PairFlags&, const PairPassOptions&);

}  // namespace sphlua
