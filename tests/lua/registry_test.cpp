// The model registry's extension points (models/registry.hpp): an equation
// of state and an optional pass declared here, in the test suite, with no
// edit to the engine or the Lua layer, are read from a deck (parameters,
// ranges, refusals with the deck line), listed by --list-models' code, and
// run.
#include <catch2/catch.hpp>

#include <cmath>
#include <mutex>
#include <sstream>

#include "model_list.hpp"
#include "models/model_entries.hpp"
#include "support.hpp"

using Catch::Matchers::Contains;
using test::run_text;

namespace {

// The linear EOS under another name and parameter: a deck using it must run
// bitwise as the same deck with the built-in linear EOS.
struct TestBulkEos {
  static constexpr const char* kind = "test-bulk";
  static constexpr const char* title = "test bulk";
  static constexpr const char* summary = "P = bulk (rho/rho0 - 1), the linear EOS under another name (tests)";
  static std::vector<sphlua::ParamSpec> params() { return {sphlua::positive("bulk", "Pa", "bulk modulus")}; }
  TestBulkEos(const sphlua::ModelParams& p, sphlua::Real rho0_) : rho0(rho0_), K(p.number("bulk")) {}
  sphlua::Real rho0, K;
  sphlua::EosState operator()(sphlua::Real rho, sphlua::Real) const { return {K * (rho / rho0 - 1.0), K / rho}; }
};

// Linear drag a -= k v on every particle, at the end of the force evaluation.
template <int D>
class TestDragPass final : public sphlua::Pass<D> {
 public:
  explicit TestDragPass(double k) : k_(k) {}
  std::string name() const override { return "test_drag"; }
  sphlua::Stage stage() const override { return sphlua::Stage::Correction; }
  std::string terms() const override { return "a -= k v (k = " + std::to_string(k_) + ")"; }
  void run(sphlua::StepContext<D>& ctx) override {
    for (std::size_t i = 0; i < ctx.P.owned; ++i) ctx.P.a[i] -= k_ * ctx.P.v[i];
  }

 private:
  double k_;
};

template <int D>
std::unique_ptr<sphlua::Pass<D>> make_drag(const sphlua::ModelParams& p, const sphlua::SceneSpec&) {
  return std::make_unique<TestDragPass<D>>(p.number("k"));
}

void register_test_models() {
  static std::once_flag once;
  std::call_once(once, [] {
    sphlua::register_eos(sphlua::eos_entry<TestBulkEos>());
    sphlua::PassModel drag;
    drag.name = "test_drag";
    drag.summary = "linear drag a -= k v (tests)";
    drag.params = {sphlua::positive("k", "1/s", "drag rate")};
    drag.stage = sphlua::Stage::Correction;
    drag.pass1 = &make_drag<1>;
    drag.pass2 = &make_drag<2>;
    drag.pass3 = &make_drag<3>;
    sphlua::register_pass(drag);
  });
}

// A bar sliding freely at 10 m/s (no forces but the drag): v = v0 exp(-k t).
std::string bar(const std::string& eos, const std::string& extra) {
  return "local m = sph.material{ name = 'm', rho0 = 2700, eos = " + eos +
         " }\n"
         "local sim = sph.simulation{ dim = 1, t_end = 1e-4, viscosity = false" + extra +
         " }\n"
         "local b = sim:body{ name = 'bar', material = m, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.0005, "
         "velocity = { 10 } }\n"
         "sim:run()\n"
         "local s = sim:state()\n"
         "sim:report('v', s:mean('vx'))\n"
         "sim:report('x', s:mean('x'))\n"
         "sim:report('t', s.time)\n";
}

}  // namespace

TEST_CASE("registry: an EOS declared outside the engine is read, checked and run like a built-in one", "[registry]") {
  register_test_models();
  const auto builtin = run_text("linear.lua", bar("{ kind = 'linear', K = 70e9 }", ""));
  const auto added = run_text("bulk.lua", bar("{ kind = 'test-bulk', bulk = 70e9 }", ""));
  REQUIRE(builtin.ok);
  REQUIRE(added.ok);
  CHECK(added.record.metrics.at("x") == builtin.record.metrics.at("x"));
  CHECK(added.record.metrics.at("v") == builtin.record.metrics.at("v"));
  // its schema is the deck's: a range, a missing key, a key of another kind
  CHECK_THAT(run_text("bad1.lua", bar("{ kind = 'test-bulk', bulk = -1 }", "")).message,
             Contains("bad1.lua:1: sph.material: option 'eos.bulk' must be > 0, got -1"));
  CHECK_THAT(run_text("bad2.lua", bar("{ kind = 'test-bulk' }", "")).message,
             Contains("missing required option 'eos.bulk' (a number > 0, Pa)"));
  CHECK_THAT(run_text("bad3.lua", bar("{ kind = 'test-bulk', K = 1 }", "")).message,
             Contains("option 'eos.K' applies to kind 'linear' only, this one is 'test-bulk'"));
  std::ostringstream list;
  sphlua::lua::print_model_list(list);
  CHECK_THAT(list.str(), Contains("### `test-bulk` (test bulk)"));
}

TEST_CASE("registry: an optional pass declared outside the engine is enabled by name and runs in its stage", "[registry]") {
  register_test_models();
  const double k = 2000.0;
  const auto o = run_text("drag.lua", bar("{ kind = 'linear', K = 70e9 }", ", test_drag = { k = 2000 }"));
  REQUIRE(o.ok);
  const double t = o.record.metrics.at("t");
  // the leapfrog's error in exp(-k t) is O((k dt)^2) per unit time: far below 1e-4 here
  CHECK(std::abs(o.record.metrics.at("v") / (10.0 * std::exp(-k * t)) - 1) < 1e-4);
  CHECK_THAT(run_text("drag0.lua", bar("{ kind = 'linear', K = 70e9 }", ", test_drag = { k = 0 }")).message,
             Contains("option 'test_drag.k' must be > 0, got 0"));
  CHECK_THAT(run_text("drag1.lua", bar("{ kind = 'linear', K = 70e9 }", ", test_drag = { k = 1, kk = 1 }")).message,
             Contains("unknown option 'kk' in 'test_drag'"));
}
