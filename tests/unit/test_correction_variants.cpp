// The correction's variants: what each conserves, measured on an asymmetric
// rods impact (a rod at 10 m/s onto a half-length rod at rest), where no
// symmetry hides a momentum error.
#include <catch2/catch.hpp>

#include "rods_scene.hpp"

using namespace sphlua;
using namespace sphlua::test;

namespace {
struct Drift {
  double momentum, energy, ke_recovery;
};

Drift run(CorrectionForm form, bool correction) {
  RodsOptions o;
  o.n = 100;
  o.correction = correction;
  SceneSpec s = rods_scene(o);
  s.correction.form = form;
  auto& right = s.bodies[1];
  right.x.resize(right.x.size() / 2);
  right.v.assign(right.x.size(), {0, 0, 0});
  auto sim = Simulation::create(s);
  double p0 = 0, e0 = -1, ke0 = 0;
  Drift d{0, 0, 0};
  sim->add_hook(1, [&](StepView& v) {
    if (e0 < 0) { p0 = v.momentum()[0]; e0 = v.total_energy(); ke0 = v.kinetic_energy(); }
    d.momentum = std::max(d.momentum, std::abs(v.momentum()[0] - p0) / std::abs(p0));
    d.energy = std::max(d.energy, std::abs(v.total_energy() - e0) / e0);
  });
  sim->run();
  d.ke_recovery = sim->state().kinetic_energy() / ke0;
  return d;
}
}  // namespace

TEST_CASE("correction variants: the conservative form keeps momentum and energy", "[correction]") {
  const Drift av = run(CorrectionForm::Paper, false);
  const Drift paper = run(CorrectionForm::Paper, true);
  const Drift shepard = run(CorrectionForm::Shepard, true);
  const Drift cons = run(CorrectionForm::Conservative, true);
  INFO("AV alone:     momentum " << av.momentum << " energy " << av.energy << " ke " << av.ke_recovery);
  INFO("paper:        momentum " << paper.momentum << " energy " << paper.energy << " ke " << paper.ke_recovery);
  INFO("shepard:      momentum " << shepard.momentum << " energy " << shepard.energy << " ke " << shepard.ke_recovery);
  INFO("conservative: momentum " << cons.momentum << " energy " << cons.energy << " ke " << cons.ke_recovery);
  // AV alone conserves both (its energy goes to heat, booked exactly)
  CHECK(av.momentum < 1e-12);
  CHECK(av.energy < 2e-4);
  // the paper's form does not: its smoothed field does not sum to zero
  CHECK(paper.momentum > 1e-6);
  CHECK(shepard.momentum > 1e-6);
  // the conservative form does, to round-off and to the integrator's accuracy
  CHECK(cons.momentum < 1e-12);
  CHECK(cons.energy < 2e-4);
  CHECK(cons.energy < 0.2 * paper.energy);
  // and all three forms still give back kinetic energy that AV alone loses
  CHECK(paper.ke_recovery > av.ke_recovery);
  CHECK(cons.ke_recovery > av.ke_recovery);
}
