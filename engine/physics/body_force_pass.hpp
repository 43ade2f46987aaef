// Uniform body force (gravity): dv/dt += g. Present only when g != 0.
#pragma once
#include "pipeline/pass.hpp"

namespace sphlua {

template <int D>
class BodyForcePass final : public Pass<D> {
 public:
  explicit BodyForcePass(typename Dim<D>::Vec g) : g_(g) {}
  std::string name() const override { return "body_force"; }
  Stage stage() const override { return Stage::Pair2; }
  std::string terms() const override { return "uniform body force g"; }
  void run(StepContext<D>& ctx) override {
    for (auto& a : ctx.P.a) a += g_;
  }

 private:
  typename Dim<D>::Vec g_;
};

}  // namespace sphlua
