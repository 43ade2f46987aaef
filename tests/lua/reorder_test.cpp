// The deck side of particle reordering: reorder_every and the body option
// order are checked like every other option, --dry-run names the choice,
// and the step view lists the stable id.
#include <catch2/catch.hpp>

#include <string>

#include "support.hpp"

using Catch::Matchers::Contains;
using sphlua::lua::ErrorKind;
using test::run_text;

namespace {

// A 2-D block of 10 x 6 particles, stored `order`, with `reorder`.
std::string block(const std::string& sim_options, const std::string& body_options = "") {
  return R"(
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 2, max_steps = 3, dt = 1e-8 )" +
         sim_options + R"( }
local b = sim:body{ name = "b", material = al, dx = 1e-3, velocity = { 1, 0 },
  shape = sph.rectangle{ min = { 0, 0 }, max = { 0.01, 0.006 } } )" +
         body_options + R"( }
)";
}

}  // namespace

TEST_CASE("reorder_every and order are checked", "[options][reorder]") {
  CHECK_THAT(failure(run_text("r1.lua", block(", reorder_every = -1"))),
             Contains("r1.lua:3: sph.simulation: option 'reorder_every' must be >= 0, got -1"));
  CHECK_THAT(failure(run_text("r2.lua", block(", reorder_every = 1.5"))), Contains("option 'reorder_every' must be an integer"));
  CHECK_THAT(failure(run_text("r3.lua", block(", reorder_every = 'often'"))), Contains("option 'reorder_every'"));
  CHECK_THAT(failure(run_text("r4.lua", block(", reoder_every = 2"))),
             Contains("unknown option 'reoder_every' (did you mean 'reorder_every'?"));
  CHECK_THAT(failure(run_text("r5.lua", block("", ", order = 'random'"))),
             Contains("option 'order' must be one of 'lattice', 'shuffled', got 'random'"));
}

TEST_CASE("the step view lists id; --dry-run names the particle order", "[reorder]") {
  // shuffled and reordered: the ids are a permutation of 0..59, not in build order
  const auto o = run_text("ids.lua", block(", reorder_every = 1", ", order = 'shuffled'") + R"(
sim:run()
local ids = sim:state():values("id", b)
local seen, in_order = {}, 0
for k, id in ipairs(ids) do
  assert(id == math.floor(id) and id >= 0 and id < 60 and not seen[id], "bad id " .. id)
  seen[id] = true
  if id == k - 1 then in_order = in_order + 1 end
end
sim:report("count", #ids)
sim:report("in_order", in_order)
)");
  INFO(o.message);
  REQUIRE(o.ok);
  CHECK(o.record.metrics.at("count") == 60);
  CHECK(o.record.metrics.at("in_order") < 30);

  // lattice order, no reorder: id is the build index
  const auto plain = run_text("plain.lua", block("") + R"(
sim:run()
for k, id in ipairs(sim:state():values("id", b)) do assert(id == k - 1) end
)");
  INFO(plain.message);
  CHECK(plain.ok);

  test::DeckOptions dry;
  dry.dry_run = true;
  const auto d = run_text("dry.lua", block(", reorder_every = 4") + "sim:run()\n", dry);
  REQUIRE(d.ok);
  CHECK_THAT(d.out, Contains("particle order: Morton curve"));
  CHECK_THAT(d.out, Contains("reorder_every = 4"));
  const auto d0 = run_text("dry0.lua", block("") + "sim:run()\n", dry);
  REQUIRE(d0.ok);
  CHECK_THAT(d0.out, Contains("particle order: build order (reorder_every = 0)"));
}
