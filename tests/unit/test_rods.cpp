// P1, two elastic rods: the paper's first result, and conservation checks.
#include <catch2/catch.hpp>

#include "rods_scene.hpp"

using namespace sphlua;
using namespace sphlua::test;

namespace {

struct RodsResult {
  double ke_recovery, contact_time, rebound_left, rebound_right, peak_stress;
  double max_energy_drift, max_momentum;
};

RodsResult run_rods(const RodsOptions& o) {
  auto sim = Simulation::create(rods_scene(o));
  RodsResult r{};
  double ke0 = -1, e0 = 0, fmax = 0, t_last_force = 0;
  sim->add_hook(1, [&](StepView& s) {
    const double ke = s.kinetic_energy();
    const double et = s.total_energy();
    if (ke0 < 0) { ke0 = ke; e0 = et; }
    r.max_energy_drift = std::max(r.max_energy_drift, std::abs(et - e0) / e0);
    r.max_momentum = std::max(r.max_momentum, std::abs(s.momentum()[0]));
    const double f = std::abs(s.contact_force(0)[0]);
    fmax = std::max(fmax, f);
    if (f > 1e-3 * fmax) t_last_force = s.time();
    // interface stress: mean over the 4 particles each side of the contact
    const double sl = s.reduce("sigma_xx", Reduce::Mean, {0, o.n - 4, 4});
    const double sr = s.reduce("sigma_xx", Reduce::Mean, {1, 0, 4});
    r.peak_stress = std::min(r.peak_stress, 0.5 * (sl + sr));
  });
  sim->run();
  auto& s = sim->state();
  r.ke_recovery = s.kinetic_energy() / ke0;
  const double mass = o.rho0 * o.L;
  r.rebound_left = s.momentum(0)[0] / mass;
  r.rebound_right = s.momentum(1)[0] / mass;
  r.contact_time = t_last_force;
  return r;
}

}  // namespace

TEST_CASE("rods: AV alone loses kinetic energy, the correction gives it back", "[rods][physics]") {
  RodsOptions o;
  const double c0 = rods_c0(o), tc = 2 * o.L / c0, sig = o.rho0 * c0 * o.v0;
  o.correction = false;
  const auto av = run_rods(o);
  o.correction = true;
  const auto cr = run_rods(o);
  INFO("AV:   ke_recovery " << av.ke_recovery << " contact " << av.contact_time / tc << " rebound "
       << av.rebound_left << " " << av.rebound_right << " peak " << av.peak_stress / sig);
  INFO("corr: ke_recovery " << cr.ke_recovery << " contact " << cr.contact_time / tc << " rebound "
       << cr.rebound_left << " " << cr.rebound_right << " peak " << cr.peak_stress / sig);
  CHECK(av.ke_recovery < 0.97);
  CHECK(cr.ke_recovery >= 0.95);
  CHECK(1 - cr.ke_recovery <= 0.5 * (1 - av.ke_recovery));
  CHECK(std::abs(cr.contact_time / tc - 1) < 0.03);
  CHECK(std::abs(cr.rebound_left / -o.v0 - 1) < 0.02);
  CHECK(std::abs(cr.rebound_right / o.v0 - 1) < 0.02);
}

TEST_CASE("rods: momentum is conserved to round-off with AV on", "[rods][conservation]") {
  RodsOptions o;
  o.n = 100;
  const auto r = run_rods(o);
  const double p_scale = o.rho0 * o.L * o.v0;  // one rod's momentum
  CHECK(r.max_momentum / p_scale < 1e-12);
}

TEST_CASE("rods: total energy is conserved to 1e-4 with AV off, to second order in dt", "[rods][conservation]") {
  // Leapfrog conserves a shadow energy: the measured total energy carries a
  // bounded offset of order dt^2 sum m |a|^2, set here by the impact's
  // initial velocity jump (about 1e-4 at cfl 0.3, no growth afterwards). A
  // first-order error in the energy bookkeeping would instead drift and
  // halve, not quarter, with dt.
  RodsOptions o;
  o.av = false;
  auto drift = [&](double cfl) {
    auto scene = rods_scene(o);
    scene.cfl = cfl;
    auto sim = Simulation::create(scene);
    double e0 = -1, worst = 0;
    sim->add_hook(1, [&](StepView& s) {
      if (e0 < 0) e0 = s.total_energy();
      worst = std::max(worst, std::abs(s.total_energy() - e0) / e0);
    });
    sim->run();
    return worst;
  };
  const double d2 = drift(0.2), d1 = drift(0.1);
  INFO("max relative drift: " << d2 << " at cfl 0.2, " << d1 << " at cfl 0.1");
  CHECK(d2 < 1e-4);
  CHECK(d1 / d2 < 0.35);
}
