// The correction's shock limiter (physics/correction_limiter_pass.hpp) keeps
// what the conservative form conserves: its pair weight is symmetric, so
// the limited AV field still sums to zero (momentum exact), and the energy
// term is the work of the correction's acceleration (the energy rate
// balances to round-off at every step). Measured on the asymmetric rods
// impact of test_correction_variants.cpp, where no symmetry hides an error.
#include <catch2/catch.hpp>

#include "rods_scene.hpp"

using namespace sphlua;
using namespace sphlua::test;

namespace {
struct Budget {
  double momentum = 0;  // max |p - p0| / |p0|
  double energy = 0;    // max |E - E0| / E0
  double rate = 0;      // max |sum m (v . a + de_new + de)| / sum m |v . a|, v the half-step velocity
  double ke_recovery = 0;
  double max_shock_f = 0;
};

Budget run(CorrectionForm form, CorrectionLimiter limiter, bool correction = true) {
  RodsOptions o;
  o.n = 100;
  o.correction = correction;
  SceneSpec s = rods_scene(o);
  s.correction.form = form;
  s.correction.limiter = limiter;
  auto& right = s.bodies[1];
  right.x.resize(right.x.size() / 2);
  right.v.assign(right.x.size(), {0, 0, 0});
  auto sim = Simulation::create(s);
  double p0 = 0, e0 = -1, ke0 = 0, t_prev = 0;
  Budget b;
  sim->add_hook(1, [&](StepView& v) {
    if (e0 < 0) { p0 = v.momentum()[0]; e0 = v.total_energy(); ke0 = v.kinetic_energy(); }
    b.momentum = std::max(b.momentum, std::abs(v.momentum()[0] - p0) / std::abs(p0));
    b.energy = std::max(b.energy, std::abs(v.total_energy() - e0) / e0);
    // The step's force evaluation saw v^{n+1/2} = v^{n+1} - dt/2 a^{n+1}:
    // the work of its forces (de_new, de) against m v . a.
    const double dt = v.time() - t_prev;
    t_prev = v.time();
    if (v.step() == 0) return;
    const auto m = v.values("m"), vx = v.values("vx"), ax = v.values("ax"), dn = v.values("de_new"),
               de = v.values("de");
    double sum = 0, scale = 0;
    for (std::size_t i = 0; i < m.size(); ++i) {
      const double vh = vx[i] - 0.5 * dt * ax[i];
      sum += m[i] * (vh * ax[i] + dn[i] + de[i]);
      scale += m[i] * std::abs(vh * ax[i]);
    }
    if (scale > 0) b.rate = std::max(b.rate, std::abs(sum) / scale);
    if (correction && limiter == CorrectionLimiter::Shock) b.max_shock_f = std::max(b.max_shock_f, v.reduce("shock_f", Reduce::Max));
  });
  sim->run();
  b.ke_recovery = sim->state().kinetic_energy() / ke0;
  return b;
}
}  // namespace

TEST_CASE("correction limiter: the conservative form keeps momentum and energy exact", "[correction]") {
  const Budget av = run(CorrectionForm::Conservative, CorrectionLimiter::None, false);
  const Budget cons = run(CorrectionForm::Conservative, CorrectionLimiter::None);
  const Budget limited = run(CorrectionForm::Conservative, CorrectionLimiter::Shock);
  const Budget paper = run(CorrectionForm::Paper, CorrectionLimiter::Shock);
  INFO("AV alone:            momentum " << av.momentum << " energy " << av.energy << " rate " << av.rate << " ke " << av.ke_recovery);
  INFO("conservative:        momentum " << cons.momentum << " energy " << cons.energy << " rate " << cons.rate << " ke " << cons.ke_recovery);
  INFO("conservative, limit: momentum " << limited.momentum << " energy " << limited.energy << " rate " << limited.rate
                                        << " ke " << limited.ke_recovery << " max f " << limited.max_shock_f);
  INFO("paper, limited:      momentum " << paper.momentum << " energy " << paper.energy << " rate " << paper.rate);
  // the energy rate of every step balances to round-off, as with AV alone
  CHECK(av.rate < 1e-12);
  CHECK(cons.rate < 1e-12);
  CHECK(limited.rate < 1e-12);
  // the paper's form books its energy apart from its acceleration: the check sees it
  CHECK(paper.rate > 1e-6);
  // momentum to round-off: the pair weight is symmetric
  CHECK(limited.momentum < 1e-12);
  CHECK(paper.momentum > 1e-6);
  CHECK(limited.energy < 2e-4);
  // the limiter acted (the impact's step wave is a weak shock on the lattice)
  // and still left most of the correction: kinetic energy between AV alone
  // and the unlimited correction, closer to the latter
  CHECK(limited.max_shock_f > 0);
  CHECK(limited.ke_recovery > av.ke_recovery + 0.8 * (cons.ke_recovery - av.ke_recovery));
  CHECK(limited.ke_recovery <= cons.ke_recovery);
}
