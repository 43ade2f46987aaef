// The neighbour-search pass: the pair list at the current positions, from
// the Verlet list (rebuilt when a particle has moved too far, see
// neighbors/pair_list.hpp).
#pragma once
#include "parallel/pair_loop.hpp"
#include "pipeline/pass.hpp"

namespace sphlua {

// fill_store (the "store" policy): the pair filter also evaluates W and F of
// every pair into the store (PairList::update), for the pair passes after it.
template <int D, class Kernel>
class NeighbourPass final : public Pass<D> {
 public:
  explicit NeighbourPass(Real skin, bool fill_store = false) : skin_(skin), fill_store_(fill_store) {}
  std::string name() const override { return "neighbour_search"; }
  Stage stage() const override { return Stage::Neighbours; }
  std::string terms() const override {
    const std::string kept = fill_store_ ? ", W and grad W kept per pair" : "";
    if (skin_ <= 0) return "cell-linked list every step, symmetric pair list" + kept;
    return "Verlet list (cell-linked list, skin " + std::to_string(skin_) +
           " of the support, rebuilt after a displacement of half the skin), symmetric pair list" + kept;
  }
  void run(StepContext<D>& ctx) override {
    auto& P = ctx.P;
    // one body: no pair is between bodies, and the filter need not load two
    // body indices per candidate to find out (ghosts are far pairs by index)
    const std::vector<int>* body = ctx.bodies > 1 ? &P.body : nullptr;
    if (fill_store_) {
      ctx.pairs.template update<Kernel>(P.x, P.h, body, P.owned, false, ctx.store, inverse_h(P.h, ih_));
    } else {
      ctx.pairs.template update<Kernel>(P.x, P.h, body, P.owned);
      if (ctx.store) ctx.store->invalidate();  // new pairs, new positions
    }
  }

 private:
  Real skin_;
  bool fill_store_;
  std::vector<Real> ih_;  // 1/h per particle (scratch)
};

}  // namespace sphlua
