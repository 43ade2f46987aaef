// The neighbour-search pass: the pair list at the current positions, from
// the Verlet list (rebuilt when a particle has moved too far, see
// neighbors/pair_list.hpp).
#pragma once
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D, class Kernel>
class NeighbourPass final : public Pass<D> {
 public:
  explicit NeighbourPass(Real skin) : skin_(skin) {}
  std::string name() const override { return "neighbour_search"; }
  Stage stage() const override { return Stage::Neighbours; }
  std::string terms() const override {
    if (skin_ <= 0) return "cell-linked list every step, symmetric pair list with W and grad W";
    return "Verlet list (cell-linked list, skin " + std::to_string(skin_) +
           " of the support, rebuilt after a displacement of half the skin), symmetric pair list with W and grad W";
  }
  void run(StepContext<D>& ctx) override {
    ctx.pairs.template update<Kernel>(ctx.P.x, ctx.P.h, &ctx.P.body, ctx.P.owned);
    if (ctx.store) ctx.store->invalidate();  // new pairs, new positions
  }

 private:
  Real skin_;
};

}  // namespace sphlua
