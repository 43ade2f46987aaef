// The predictor-corrector integrator: second order, conservative with AV
// off, the same rods physics as the leapfrog, and a constitutive update that
// integrates from the start of the step (not twice).
#include <catch2/catch.hpp>

#include <cmath>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"
#include "rods_scene.hpp"
#include "test_support.hpp"

using namespace sphlua;
using namespace sphlua::test;

namespace {

struct Run {
  double ke_recovery = 0, max_energy_drift = 0, max_momentum = 0;
  long steps = 0;
};

Run run(SceneSpec scene) {
  auto sim = Simulation::create(std::move(scene));
  Run r;
  double ke0 = -1, e0 = 0;
  sim->add_hook(1, [&](StepView& s) {
    if (ke0 < 0) { ke0 = s.kinetic_energy(); e0 = s.total_energy(); }
    r.max_energy_drift = std::max(r.max_energy_drift, std::abs(s.total_energy() - e0) / e0);
    r.max_momentum = std::max(r.max_momentum, std::abs(s.momentum()[0]));
  });
  const RunStats st = sim->run();
  r.ke_recovery = sim->state().kinetic_energy() / ke0;
  r.steps = st.steps;
  return r;
}

SceneSpec rods(bool av, bool correction, IntegratorKind integ, double cfl = 0.3) {
  RodsOptions o;
  o.av = av;
  o.correction = correction;
  SceneSpec s = rods_scene(o);
  s.integrator = integ;
  s.cfl = cfl;
  return s;
}

// v_x = -k x on a 2-D block: L = diag(-k, 0, 0) everywhere, so S and eps_p
// of an interior particle follow closed forms (see test_plane_strain.cpp).
struct Straining {
  double sxx, eps_p, t;
};

Straining straining(IntegratorKind integ, double yield) {
  SceneSpec s = straining_block(steel(yield));
  s.integrator = integ;
  auto sim = Simulation::create(s);
  sim->advance(20);
  auto& st = sim->state();
  const Selection one = centre_particle(st);
  return {st.reduce("s_xx", Reduce::Mean, one), st.reduce("eps_p", Reduce::Mean, one), st.time()};
}

}  // namespace

TEST_CASE("predictor-corrector: rods with AV off conserve energy, to second order in dt", "[integrator][conservation]") {
  // Not symplectic, so the error is a slow drift rather than a bounded
  // offset, but of second order: it must quarter (< 0.35) when dt halves.
  const Run a = run(rods(false, false, IntegratorKind::PredictorCorrector, 0.2));
  const Run b = run(rods(false, false, IntegratorKind::PredictorCorrector, 0.1));
  INFO("drift " << a.max_energy_drift << " at cfl 0.2 (" << a.steps << " steps), " << b.max_energy_drift
       << " at cfl 0.1 (" << b.steps << " steps)");
  CHECK(a.max_energy_drift < 5e-3);  // measured 2.7e-3 (leapfrog: 1e-4, bounded)
  CHECK(b.max_energy_drift / a.max_energy_drift < 0.35);
  CHECK(a.ke_recovery > 0.97);
}

TEST_CASE("predictor-corrector: the rods' correction result matches the leapfrog's", "[integrator][rods]") {
  const Run lf = run(rods(true, true, IntegratorKind::Leapfrog));
  const Run pc = run(rods(true, true, IntegratorKind::PredictorCorrector));
  const Run pc_av = run(rods(true, false, IntegratorKind::PredictorCorrector));
  INFO("ke_recovery: leapfrog + correction " << lf.ke_recovery << ", predictor-corrector + correction "
       << pc.ke_recovery << ", predictor-corrector AV alone " << pc_av.ke_recovery);
  CHECK(pc.ke_recovery >= 0.95);
  CHECK(std::abs(pc.ke_recovery - lf.ke_recovery) < 0.01);
  CHECK(pc_av.ke_recovery < 0.94);  // AV alone loses ~8 % whatever the integrator
  CHECK(pc.max_momentum < 1e-12 * 2700 * 0.1 * 10);  // symmetric impact: zero to round-off
}

TEST_CASE("predictor-corrector: stress and plastic strain integrate from the start of the step", "[integrator][strength]") {
  // S_xx = -4 mu k t / 3 while elastic; once yielded (q = 2 mu k t reaches Y)
  // eps_p grows at 2k/3. A corrector that started from the predicted state
  // would count the predictor's half step twice: 1.5x both.
  const double mu = 80e9, k = 100.0;
  for (IntegratorKind integ : {IntegratorKind::Leapfrog, IntegratorKind::PredictorCorrector}) {
    const Straining el = straining(integ, 1e30);
    INFO((integ == IntegratorKind::Leapfrog ? "leapfrog" : "predictor-corrector") << ": S_xx " << el.sxx
         << ", reference " << -4 * mu * k * el.t / 3);
    CHECK(el.sxx == Approx(-4 * mu * k * el.t / 3).epsilon(0.02));
    const double Y = 1.6e6;  // reached at t_y = Y / (2 mu k) = 1e-7 s, half way
    const Straining pl = straining(integ, Y);
    const double ref = 2.0 / 3.0 * k * (pl.t - Y / (2 * mu * k));
    INFO("eps_p " << pl.eps_p << ", reference " << ref);
    CHECK(pl.eps_p == Approx(ref).epsilon(0.05));
  }
}
