// The neighbour pass for each kernel, for one dimension, SPHLUA_DIM: this
// file is compiled once per dimension (engine/CMakeLists.txt).
#include "neighbors/neighbour_pass.hpp"

#include "pipeline/pass_factories.hpp"

namespace sphlua {

template <int D>
std::unique_ptr<Pass<D>> make_neighbour_pass(bool wendland, Real skin, bool fill_store) {
  if (wendland) return std::make_unique<NeighbourPass<D, WendlandC2<D>>>(skin, fill_store);
  return std::make_unique<NeighbourPass<D, CubicSpline<D>>>(skin, fill_store);
}

template std::unique_ptr<Pass<SPHLUA_DIM>> make_neighbour_pass<SPHLUA_DIM>(bool, Real, bool);

}  // namespace sphlua
