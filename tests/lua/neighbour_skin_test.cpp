// The Verlet skin as a deck option: checked like every other option, and a
// physics no-op. A block thrown at a mirror wall moves several lattice
// spacings and crushes; with skin 0 (re-listed every step), 0.2 (the
// default) and 0.8 the final state agrees to round-off (the pair sums are
// taken in a different order, nothing more), and a larger skin re-lists less
// often. A rebuild criterion that let a pair enter the support unlisted, or
// ghosts left stale between rebuilds, would show as differences of the
// order of the wall's push, far above the tolerance.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "support.hpp"

using Catch::Matchers::Contains;
using sphlua::lua::ErrorKind;
using test::run_text;

namespace {

// 20 x 10 particles at 300 m/s into a free-slip wall, 300 steps of 5e-8 s:
// 4.5 mm, 4.5 lattice spacings, of flight and crush.
std::string crush(const std::string& sim_options) {
  return R"(
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 },
  strength = { kind = "von-mises", mu = 26e9, yield = 0.3e9 } }
local sim = sph.simulation{ dim = 2, max_steps = 300, dt = 5e-8,
  viscosity = { alpha = 1, beta = 1 } )" +
         sim_options + R"( }
local b = sim:body{ name = "b", material = al, dx = 1e-3, velocity = { 0, -300 },
  shape = sph.rectangle{ min = { 0, 0.0005 }, max = { 0.02, 0.0105 } } }
sim:plane{ name = "wall", point = { 0, 0 }, normal = { 0, 1 }, kind = "free-slip" }
sim:run()
local s = sim:state()
local y = s:values("y", b)
for k, v in ipairs(s:values("x", b)) do sim:report("x" .. k, v) end
for k, v in ipairs(y) do sim:report("y" .. k, v) end
sim:report("ymin", s:min("y", b))
)";
}

}  // namespace

TEST_CASE("neighbour_skin is checked", "[options][neighbours]") {
  CHECK_THAT(failure(run_text("s1.lua", crush(", neighbour_skin = -0.1"))), Contains("option 'neighbour_skin'"));
  CHECK_THAT(failure(run_text("s2.lua", crush(", neighbour_skin = 1.5"))), Contains("option 'neighbour_skin'"));
  CHECK_THAT(failure(run_text("s3.lua", crush(", neighbour_skin = 'wide'"))), Contains("option 'neighbour_skin'"));
  CHECK_THAT(failure(run_text("s4.lua", crush(", neighbor_skin = 0.3"))),
             Contains("unknown option 'neighbor_skin' (did you mean 'neighbour_skin'?"));
}

TEST_CASE("the Verlet skin changes the re-listing, not the result", "[neighbours]") {
  const auto tight = run_text("skin0.lua", crush(", neighbour_skin = 0"));
  const auto normal = run_text("skin02.lua", crush(""));
  const auto wide = run_text("skin08.lua", crush(", neighbour_skin = 0.8"));
  for (const auto* o : {&tight, &normal, &wide}) {
    INFO(o->message);
    REQUIRE(o->ok);
    REQUIRE(o->record.stats);
  }
  // skin 0: a new list at every force evaluation (the start and each step)
  CHECK(tight.record.stats->neighbour_rebuilds == 301);
  CHECK(normal.record.stats->neighbour_rebuilds < 301);
  CHECK(wide.record.stats->neighbour_rebuilds < normal.record.stats->neighbour_rebuilds);
  CHECK(wide.record.stats->neighbour_rebuilds >= 2);  // the block does move a skin's worth
  // the block (its lowest particles at 1 mm) has reached the wall and rests on its mirror layer
  CHECK(tight.record.metrics.at("ymin") < 0.6e-3);
  REQUIRE(tight.record.metrics.size() == 401);  // x and y of 200 particles, ymin
  double worst = 0;
  for (const auto& [name, v] : tight.record.metrics) {
    if (name == "ymin") continue;
    worst = std::max({worst, std::abs(normal.record.metrics.at(name) - v), std::abs(wide.record.metrics.at(name) - v)});
  }
  INFO("largest position difference " << worst << " m");
  CHECK(worst < 1e-14);  // round-off of 300 steps on 1e-2 m positions (measured: ~4e-18)
}
