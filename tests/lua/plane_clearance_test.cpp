// A body must not start on (or behind) a mirror plane: such a particle
// coincides with its own ghost image. The usual cause, a lattice origin that
// puts a row of sites on the plane, is refused before the run, naming the
// sim:body line, the plane and the fix; the same block half a spacing up runs.
#include <catch2/catch.hpp>

#include <string>

#include "support.hpp"

using Catch::Matchers::Contains;
using sphlua::lua::ErrorKind;
using test::run_text;

namespace {

// A 10 x 6 block from y = ymin on a floor at y = 0, its lattice anchored at `origin`.
std::string on_floor(const std::string& origin, const std::string& ymin = "0") {
  return R"(
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 2, max_steps = 3, dt = 1e-8 }
sim:body{ name = "b", material = al, dx = 1e-3, velocity = { 0, -10 },
  shape = sph.rectangle{ min = { 0, )" +
         ymin + R"( }, max = { 0.01, 0.006 } }, )" +
         origin + R"( }
sim:plane{ name = "floor", point = { 0, 0 }, normal = { 0, 1 } }
sim:run()
)";
}

}  // namespace

TEST_CASE("a body starting on a mirror plane is refused", "[options][planes]") {
  // sites at origin + (k + 1/2) dx: origin dx/2 puts the first row at y = 0
  const auto bad = run_text("on_plane.lua", on_floor("origin = { 0.0005, 0.0005 }"));
  INFO(bad.message);
  CHECK_FALSE(bad.ok);
  CHECK(static_cast<int>(bad.kind) == static_cast<int>(ErrorKind::Option));
  CHECK_THAT(bad.message, Contains("on_plane.lua:4:"));
  CHECK_THAT(bad.message, Contains("option 'origin': body 'b': 10 particle(s) start within a quarter spacing of plane "
                                   "'floor' or behind it (the nearest at 0 m)"));
  CHECK_THAT(bad.message, Contains("leave origin unset"));

  // a shape reaching below the floor: its lowest row behind it
  const auto behind = run_text("behind.lua", on_floor("", "-0.002"));
  INFO(behind.message);
  CHECK_FALSE(behind.ok);
  CHECK_THAT(behind.message, Contains("20 particle(s) start within a quarter spacing of plane 'floor' or behind it "
                                      "(the nearest behind it by 0.0015 m)"));

  // the default origin (the shape's lower bound): the first row at dx/2
  const auto good = run_text("clear.lua", on_floor(""));
  INFO(good.message);
  CHECK(good.ok);
}
