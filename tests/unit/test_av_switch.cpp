// Morris-Monaghan AV switch: alpha decays away from compression, and the
// rods lose less kinetic energy than with constant AV.
#include <catch2/catch.hpp>

#include "rods_scene.hpp"

using namespace sphlua;
using namespace sphlua::test;

TEST_CASE("AV switch: alpha falls to alpha_min after the wave, less energy lost than constant AV", "[viscosity][switch]") {
  RodsOptions o;
  o.n = 100;
  auto constant = Simulation::create(rods_scene(o));
  SceneSpec s = rods_scene(o);
  s.viscosity.av_switch = AvSwitch::MorrisMonaghan;
  s.viscosity.alpha_min = 0.1;
  auto sw = Simulation::create(s);
  REQUIRE(sw->describe().find("Morris-Monaghan") != std::string::npos);
  REQUIRE(constant->describe().find("Morris-Monaghan") == std::string::npos);
  double ke0_c = 0, ke0_s = 0;
  constant->add_hook(1000000, [&](StepView& v) { ke0_c = v.kinetic_energy(); });
  sw->add_hook(1000000, [&](StepView& v) { ke0_s = v.kinetic_energy(); });
  constant->run();
  sw->run();
  const double rc = constant->state().kinetic_energy() / ke0_c;
  const double rs = sw->state().kinetic_energy() / ke0_s;
  const auto alpha = sw->state().values("alpha_av");
  const double amin = *std::min_element(alpha.begin(), alpha.end());
  const double amax = *std::max_element(alpha.begin(), alpha.end());
  INFO("ke_recovery constant AV " << rc << ", with switch " << rs << "; alpha in [" << amin << ", " << amax << "]");
  CHECK(rs > rc + 0.02);
  CHECK(amin == Approx(0.1).margin(1e-3));  // rigid rebound: nothing compresses, alpha has decayed
  CHECK(amax <= 1.0);
}
