// sim:body{ lattice = ... }: kinds and rotations from a deck, the mass and
// smoothing length they give, the errors, and the plane-clearance check with
// a rotated lattice.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>

#include "support.hpp"

using Catch::Matchers::Contains;
using sphlua::lua::ErrorKind;
using test::run_text;

namespace {

// A 2-D (or 3-D) block of `lattice` on a dry run's first step; reports count, total mass, h.
std::string block(const std::string& lattice, int dim = 2, const std::string& extra = "") {
  const std::string shape = dim == 2 ? "sph.rectangle{ min = { 0, 0.001 }, max = { 0.1, 0.061 } }"
                                     : "sph.box{ min = { 0, 0, 0 }, max = { 0.04, 0.03, 0.02 } }";
  return "local al = sph.material{ name = 'al', rho0 = 2700, eos = { kind = 'linear', K = 70e9 } }\n"
         "local sim = sph.simulation{ dim = " + std::to_string(dim) + ", max_steps = 1, hdx = 1.3 }\n"
         "local b = sim:body{ name = 'b', material = al, dx = 0.001, shape = " + shape + ", " + lattice + " }\n" +
         extra + R"(
sim:run()
local s = sim:state()
sim:report("count", s:count())
sim:report("mass", s:sum("m"))
sim:report("h_min", s:min("h"))
sim:report("h_max", s:max("h"))
)";
}

std::map<std::string, double> metrics(const std::string& name, const std::string& text) {
  const auto o = run_text(name, text);
  INFO(o.message);
  REQUIRE(o.ok);
  return o.record.metrics;
}

}  // namespace

TEST_CASE("a hexagonal or rotated body has the shape's mass and h of its number density", "[lattice]") {
  const double area = 0.1 * 0.06, rho0 = 2700, dx = 0.001;
  const auto sq = metrics("square.lua", block("lattice = 'square'"));
  CHECK(sq.at("count") == 6000);
  CHECK(sq.at("h_min") == 1.3 * dx);
  for (const char* lat : {"lattice = 'hexagonal'", "lattice = { kind = 'hexagonal', rotation = 30 }",
                          "lattice = { kind = 'hexagonal', rotation = -17.5 }"}) {
    INFO(lat);
    const auto m = metrics("hex.lua", block(lat));
    CHECK(m.at("mass") == Approx(rho0 * area).epsilon(0.01));
    CHECK(m.at("mass") == Approx(m.at("count") * rho0 * std::sqrt(3.0) / 2 * dx * dx).epsilon(1e-12));
    CHECK(m.at("h_min") == Approx(1.3 * std::sqrt(std::sqrt(3.0) / 2) * dx).epsilon(1e-14));
    CHECK(m.at("h_max") == m.at("h_min"));
  }
  for (const char* lat : {"lattice = { rotation = 30 }", "lattice = { kind = 'square', rotation = 45 }"}) {
    INFO(lat);
    const auto m = metrics("rot.lua", block(lat));
    CHECK(m.at("mass") == Approx(rho0 * area).epsilon(0.01));
    CHECK(m.at("h_min") == 1.3 * dx);  // square: h = hdx dx, bit for bit
  }
  const double vol = 0.04 * 0.03 * 0.02;
  for (const char* lat : {"lattice = 'fcc'", "lattice = { kind = 'hcp', rotation = { axis = { 1, 1, 0 }, angle = 20 } }",
                          "lattice = { kind = 'cubic', rotation = { 10, 20, 30 } }"}) {
    INFO(lat);
    const auto m = metrics("fcc.lua", block(lat, 3));
    CHECK(m.at("mass") == Approx(rho0 * vol).epsilon(0.04));
  }
}

// A disc (2-D) or sphere (3-D) of radius 10 dx centred at (0.02, 0.03[, 0.01]),
// of `lattice`: count, mass, and the extremes of its sites' distance from the
// centre and of their height.
std::string round_body(const std::string& lattice, int dim) {
  const std::string shape = dim == 2 ? "sph.disc{ center = { 0.02, 0.03 }, radius = 0.01 }"
                                     : "sph.sphere{ center = { 0.02, 0.03, 0.01 }, radius = 0.01 }";
  return "local al = sph.material{ name = 'al', rho0 = 2700, eos = { kind = 'linear', K = 70e9 } }\n"
         "local sim = sph.simulation{ dim = " + std::to_string(dim) + ", max_steps = 1, hdx = 1.3 }\n"
         "local b = sim:body{ name = 'b', material = al, dx = 0.001, shape = " + shape + ", " + lattice + " }\n" + R"(
sim:run()
local s = sim:state()
local c, axes = { 0.02, 0.03, 0.01 }, { "x", "y", "z" }
local X = {}
for d = 1, )" + std::to_string(dim) + R"( do X[d] = s:values(axes[d]) end
local rmin, rmax, low = math.huge, 0, math.huge
for i = 1, #X[1] do
  local r2 = 0
  for d = 1, #X do r2 = r2 + (X[d][i] - c[d]) ^ 2 end
  rmin, rmax = math.min(rmin, math.sqrt(r2)), math.max(rmax, math.sqrt(r2))
  low = math.min(low, X[#X][i])
end
sim:report("count", s:count())
sim:report("mass", s:sum("m"))
sim:report("r_min", rmin)
sim:report("r_max", rmax)
sim:report("lowest", low)
)";
}

TEST_CASE("a shells lattice fills a disc or sphere with round layers and the body's mass", "[lattice]") {
  const double rho0 = 2700, dx = 0.001, R = 0.01, pi = 3.14159265358979323846;
  const auto disc = metrics("rings.lua", round_body("lattice = 'shells'", 2));
  // circles of radius (k + 1/2) dx, k = 0..9, each with round(2 pi r / dx) sites
  double sites = 0;
  for (int k = 0; k < 10; ++k) sites += std::round(2 * pi * (k + 0.5));
  CHECK(disc.at("count") == sites);
  CHECK(disc.at("mass") == Approx(rho0 * pi * R * R).epsilon(0.01));
  CHECK(disc.at("r_min") == Approx(0.5 * dx).epsilon(1e-9));
  CHECK(disc.at("r_max") == Approx(R - 0.5 * dx).epsilon(1e-9));
  // every circle has a site straight below the centre: the lowest is half a
  // spacing inside the surface, as a grid's bottom row is, but alone there
  CHECK(disc.at("lowest") == Approx(0.03 - R + 0.5 * dx).epsilon(1e-9));
  const auto sphere = metrics("shells.lua", round_body("lattice = 'shells'", 3));
  CHECK(sphere.at("mass") == Approx(rho0 * 4.0 / 3.0 * pi * R * R * R).epsilon(0.01));
  CHECK(sphere.at("r_max") == Approx(R - 0.5 * dx).epsilon(1e-9));
  CHECK(sphere.at("r_min") == Approx(0.5 * dx).epsilon(1e-9));
  // the grid's disc has its outermost sites at other radii, its bottom row flat
  const auto grid = metrics("grid.lua", round_body("lattice = 'square'", 2));
  CHECK(grid.at("r_max") > R - 0.5 * dx + 0.1 * dx);
}

TEST_CASE("lattice options the dimension lacks, or misspelt, are refused at the line", "[lattice]") {
  CHECK_THAT(failure(run_text("fcc2.lua", block("lattice = 'fcc'"))),
             Contains("fcc2.lua:3: sim:body: option 'lattice' must be one of 'square', 'hexagonal', 'shells', got 'fcc'"));
  CHECK_THAT(failure(run_text("sq3.lua", block("lattice = { kind = 'square' }", 3))),
             Contains("sq3.lua:3: sim:body: option 'lattice.kind' must be one of 'cubic', 'fcc', 'hcp', 'shells', got 'square'"));
  CHECK_THAT(failure(run_text("rot3.lua", block("lattice = { kind = 'fcc', rotation = 30 }", 3))),
             Contains("rot3.lua:3: sim:body: option 'lattice.rotation' in 3-D is { axis = { x, y, z }, angle = degrees }"));
  CHECK_THAT(failure(run_text("rot2.lua", block("lattice = { rotation = { 0, 0, 30 } }"))),
             Contains("option 'lattice.rotation' in 2-D is an angle in degrees (counter-clockwise), got table"));
  CHECK_THAT(failure(run_text("typo.lua", block("lattice = { kind = 'hexagonal', rotaton = 30 }"))),
             Contains("typo.lua:3: sim:body: unknown option 'rotaton' in 'lattice' (did you mean 'rotation'?"));
  CHECK_THAT(failure(run_text("axis.lua", block("lattice = { kind = 'fcc', rotation = { axis = { 0, 0, 0 }, angle = 5 } }", 3))),
             Contains("option 'lattice.rotation.axis' must not be the zero vector"));
  CHECK_THAT(failure(run_text("one.lua", "local al = sph.material{ name = 'al', rho0 = 2700, eos = { kind = 'linear', K = 70e9 } }\n"
                                         "local sim = sph.simulation{ dim = 1, max_steps = 1 }\n"
                                         "sim:body{ name = 'b', material = al, dx = 0.001, shape = sph.segment{ from = 0, to = 0.01 }, "
                                         "lattice = 'hexagonal' }\nsim:run()\n")),
             Contains("one.lua:3: sim:body: option 'lattice' does not apply in 1-D"));
}

TEST_CASE("a rotated lattice next to a mirror plane: the clearance check still applies", "[lattice][planes]") {
  // The block's face on the floor: a rotated lattice puts some sites within dx/4 of it.
  const std::string floor = "sim:plane{ name = 'floor', point = { 0, 0.001 }, normal = { 0, 1 } }\n";
  const auto bad = run_text("rotfloor.lua", block("lattice = { rotation = 30 }", 2, floor));
  CHECK_THAT(failure(bad), Contains("rotfloor.lua:3:"));
  CHECK_THAT(bad.message, Contains("particle(s) start within a quarter spacing of plane 'floor'"));
  CHECK_THAT(bad.message, Contains("A rotated or close-packed lattice puts sites at any distance from a face"));
  // The same block a quarter spacing and a bit above the plane runs.
  const std::string below = "sim:plane{ name = 'floor', point = { 0, 0.00074 }, normal = { 0, 1 } }\n";
  CHECK(metrics("rotclear.lua", block("lattice = { rotation = 30 }", 2, below)).at("count") > 0);
  // Axis-aligned hexagonal: the first row is sqrt(3)/4 dx = 0.43 dx above the face: clear.
  CHECK(metrics("hexfloor.lua", block("lattice = 'hexagonal'", 2, floor)).at("count") > 0);
}
