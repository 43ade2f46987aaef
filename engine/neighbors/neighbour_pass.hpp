// The neighbour-search pass: rebuilds the pair list at the current positions.
#pragma once
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D, class Kernel>
class NeighbourPass final : public Pass<D> {
 public:
  std::string name() const override { return "neighbour_search"; }
  Stage stage() const override { return Stage::Neighbours; }
  std::string terms() const override { return "cell-linked list, symmetric pair list with W and grad W"; }
  void run(StepContext<D>& ctx) override { ctx.pairs.template build<Kernel>(ctx.P.x, ctx.P.h, ctx.P.owned); }
};

}  // namespace sphlua
