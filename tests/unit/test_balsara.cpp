// Balsara switch: AV stays on in compression and goes off in shear, from
// the strength scene's velocity gradient L and, in a fluid, from the pass's
// own gradient; the momentum pass really uses the per-particle alpha.
#include <catch2/catch.hpp>

#include "test_support.hpp"

using namespace sphlua;
using namespace sphlua::test;

namespace {

MaterialSpec water_like() {
  MaterialSpec m;
  m.name = "fluid";
  m.rho0 = 1000;
  m.eos = EosSpec::of("linear", {{"K", 2.2e9}});
  return m;
}

// test_support's block in v = (a x + b y, c x + d y), AV on with switch sw, 2 steps.
SceneSpec block(const MaterialSpec& m, double a, double b, double c, double d, AvSwitch sw) {
  SceneSpec s = velocity_block(m, a, b, c, d, 2);
  s.viscosity.enabled = true;
  s.viscosity.av_switch = sw;
  return s;
}

// alpha_av and |de_av| over the particles farther than 6 mm from every edge
struct Interior { double alpha_min, alpha_max, heat; };
Interior interior(Simulation& sim) {
  auto& st = sim.state();
  const auto x = st.values("x"), y = st.values("y"), al = st.values("alpha_av"), de = st.values("de_av");
  Interior r{1e300, -1e300, 0};
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::abs(x[i]) > 0.014 || std::abs(y[i]) > 0.014) continue;
    r.alpha_min = std::min(r.alpha_min, al[i]);
    r.alpha_max = std::max(r.alpha_max, al[i]);
    r.heat += std::abs(de[i]);
  }
  return r;
}

double interior_heat_plain_av(const SceneSpec& s) {
  SceneSpec plain = s;
  plain.viscosity.av_switch = AvSwitch::None;
  auto sim = Simulation::create(plain);
  sim->run();
  auto& st = sim->state();
  const auto x = st.values("x"), y = st.values("y"), de = st.values("de_av");
  double h = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::abs(x[i]) <= 0.014 && std::abs(y[i]) <= 0.014) h += std::abs(de[i]);
  return h;
}

}  // namespace

TEST_CASE("Balsara switch: off in simple shear, on in compression", "[viscosity][balsara]") {
  for (const MaterialSpec& m : {steel(), water_like()}) {
    INFO("material " << m.name << (!m.strength.any() ? " (own gradient)" : " (L)"));
    // simple shear v_x = 200/s y: div v = 0, |curl v| = 200/s, and
    // v_ij . x_ij = 200 x_ij y_ij fires the Monaghan term in half the pairs
    const SceneSpec shear = block(m, 0, 200, 0, 0, AvSwitch::Balsara);
    auto sh = Simulation::create(shear);
    REQUIRE(sh->describe().find("Balsara") != std::string::npos);
    sh->run();
    const Interior is = interior(*sh);
    const double plain = interior_heat_plain_av(shear);
    CHECK(is.alpha_max < 1e-6);
    CHECK(is.alpha_min >= 0.0);
    REQUIRE(plain > 0);
    CHECK(is.heat < 1e-6 * plain);  // the momentum pass uses alpha_i: no AV heat

    // uniform compression v = -2e5/s (x, y): curl v = 0, div v = -4e5/s
    // against 1e-4 c/h = 385/s (steel) or 114/s (fluid): f > 0.999
    auto co = Simulation::create(block(m, -2e5, 0, 0, -2e5, AvSwitch::Balsara));
    co->run();
    const Interior ic = interior(*co);
    CHECK(ic.alpha_min > 0.998);
    CHECK(ic.alpha_max <= 1.0);
  }
}

TEST_CASE("Balsara switch: a scene error without alpha > 0", "[viscosity][balsara]") {
  SceneSpec s = block(steel(), 0, 200, 0, 0, AvSwitch::Balsara);
  s.viscosity.alpha = 0;
  CHECK_THROWS_WITH(Simulation::create(s), Catch::Contains("alpha > 0"));
}
