// The smoothing option: checked like every other option; with "variable" each
// particle's h follows its density (h^D rho constant per particle) through a
// uniform compression and a uniform expansion, and the Verlet list stays
// complete while h grows (the same result as re-listing every step); with
// "constant" (the default) h never changes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "support.hpp"

using Catch::Matchers::Contains;
using sphlua::lua::ErrorKind;
using test::run_text;

namespace {

// A 2-D block of cold gas, 16 x 16 particles, given the homogeneous velocity
// v = rate x (rate < 0: compression): its interior compresses (or expands)
// uniformly. Reports, per particle, h^2 rho / (h0^2 rho0) - 1 (worst, with
// the density h was set from), the
// mean h / h0, the mean rho / rho0 of the interior, and every position.
std::string block(double rate, const std::string& sim_options) {
  return R"(
local gas = sph.material{ name = "gas", rho0 = 1, eos = { kind = "ideal-gas", gamma = 1.4 } }
local rate = )" + std::to_string(rate) +
         R"(
local sim = sph.simulation{ dim = 2, max_steps = 200, dt = 5e-4, hdx = 1.3,
  viscosity = { alpha = 1, beta = 1 } )" +
         sim_options + R"( }
local b = sim:body{ name = "b", material = gas, dx = 1 / 16, rho = 1, e = 1e-6,
  velocity = function(x, y) return rate * (x - 0.5), rate * (y - 0.5) end,
  shape = sph.rectangle{ min = { 0, 0 }, max = { 1, 1 } } }
sim:run()
local s = sim:state()
local h0 = 1.3 / 16
local h, rho, x, y = s:values("h", b), s:values("rho", b), s:values("x", b), s:values("y", b)
local drho = s:values("drho", b)
local worst, hmean, rin, nin = 0, 0, 0, 0
for i = 1, #h do
  -- h was set when the pairs were listed, from the density before the
  -- step's update rho += dt drho
  worst = math.max(worst, math.abs(h[i] ^ 2 * (rho[i] - 5e-4 * drho[i]) / h0 ^ 2 - 1))
  hmean = hmean + h[i] / h0 / #h
  sim:report("x" .. i, x[i])
  sim:report("y" .. i, y[i])
end
-- the interior: the middle 4 x 4 particles, far from the free edges
for i = 1, #h do
  local c = (1 + 200 * 5e-4 * rate)  -- the exact scale of the block after 200 steps (v = rate x)
  if math.abs(x[i] - 0.5) < 2.1 / 16 * c and math.abs(y[i] - 0.5) < 2.1 / 16 * c then
    rin = rin + rho[i]; nin = nin + 1
  end
end
sim:report("worst", worst)
sim:report("h_mean", hmean)
sim:report("rho_interior", rin / nin)
sim:report("scale", 1 + 200 * 5e-4 * rate)
)";
}

test::DeckOutcome ok(const test::DeckOutcome& o) {
  INFO(o.message);
  REQUIRE(o.ok);
  return o;
}

}  // namespace

TEST_CASE("smoothing is checked", "[options][smoothing]") {
  const auto o = run_text("sm1.lua", block(-1, ", smoothing = 'adaptive'"));
  INFO(o.message);
  CHECK_FALSE(o.ok);
  CHECK(static_cast<int>(o.kind) == static_cast<int>(ErrorKind::Option));
  CHECK_THAT(o.message, Contains("option 'smoothing'"));
}

TEST_CASE("a variable h follows the density: h^D rho constant per particle", "[smoothing]") {
  // compression to 0.9 of the size (rho ~ 1.23), and expansion to 1.1
  for (const double rate : {-1.0, 1.0}) {
    const auto v = ok(run_text("smv.lua", block(rate, ", smoothing = 'variable'")));
    const auto& m = v.record.metrics;
    const double scale = m.at("scale");
    INFO("rate " << rate << ": h/h0 mean " << m.at("h_mean") << ", interior rho " << m.at("rho_interior"));
    // the interior density is the uniform compression's 1/scale^2
    CHECK(std::abs(m.at("rho_interior") * scale * scale - 1) < 0.02);
    // h^2 rho of every particle is its first value to round-off (rho0 = 1)
    CHECK(m.at("worst") < 1e-12);
    // and h did follow: the mean h moves with the density (edge particles,
    // of lower density from the first step, keep a larger h)
    if (rate < 0) CHECK(m.at("h_mean") < 0.95);
    else CHECK(m.at("h_mean") > 1.08);
    // constant: h never moves (worst is then the density's own change)
    const auto c = ok(run_text("smc.lua", block(rate, "")));
    CHECK(c.record.metrics.at("h_mean") == 1.0);
  }
}

TEST_CASE("a growing h keeps the Verlet list complete", "[smoothing][neighbours]") {
  // The expanding block: h grows 10 %, half the default skin. Re-listing
  // every step (skin 0) and the default skin give the same positions to
  // round-off; a rebuild criterion blind to h's growth would lose the pairs
  // that entered the larger support, and the forces with them.
  const auto every = ok(run_text("skin0.lua", block(1.0, ", smoothing = 'variable', neighbour_skin = 0")));
  const auto skin = ok(run_text("skin2.lua", block(1.0, ", smoothing = 'variable', neighbour_skin = 0.2")));
  const auto wide = ok(run_text("skin05.lua", block(1.0, ", smoothing = 'variable', neighbour_skin = 0.05")));
  CHECK(skin.record.stats->neighbour_rebuilds < every.record.stats->neighbour_rebuilds);
  CHECK(wide.record.stats->neighbour_rebuilds > skin.record.stats->neighbour_rebuilds);
  double worst = 0;
  for (const auto& [name, v] : every.record.metrics) {
    if (name[0] != 'x' && name[0] != 'y') continue;
    worst = std::max({worst, std::abs(skin.record.metrics.at(name) - v), std::abs(wide.record.metrics.at(name) - v)});
  }
  INFO("largest position difference " << worst);
  CHECK(worst < 1e-13);
}
