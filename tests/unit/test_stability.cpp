// Hard cases that must stay numerically stable: a randomly perturbed lattice
// at rest, AV off with the correction requested, 100,000 steps of a vibrating
// rod, and materials that cannot work refused before the run.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"
#include "rods_scene.hpp"
#include "test_support.hpp"

using namespace sphlua;
using Catch::Matchers::Contains;

namespace {

constexpr double kDx = 1e-3, kH = 0.02, kRho0 = 2700, kK = 70e9, kMu = 26e9;

MaterialSpec elastic_al() { return test::elastic("al", kRho0, kK, kMu); }

// A 20 x 20 elastic block at rest, every particle moved by up to `shake` dx
// in x and y (fixed seed; mt19937 is fully specified, the mapping to [-1, 1)
// is ours, so the lattice is the same on every platform).
SceneSpec block(double shake, bool correction, double g) {
  SceneSpec s;
  s.dim = 2;
  s.max_steps = 2000;
  s.viscosity.enabled = true;
  s.correction.kind = correction ? CorrectionKind::ShawReid : CorrectionKind::Off;
  s.gravity = {0, -g, 0};
  if (g != 0) s.planes.push_back({"floor", {0, 0, 0}, {0, 1, 0}, PlaneKind::FreeSlip});
  s.materials.push_back(elastic_al());
  BodySpec b;
  b.name = "block";
  b.dx = kDx;
  b.x = lattice_fill(*make_rectangle({0, 0, 0}, {kH, kH, 0}), 2, kDx);
  std::mt19937 rng(20260613u);
  auto unit = [&rng] { return 2.0 * (static_cast<double>(rng()) / 4294967296.0) - 1.0; };
  for (Vec3& x : b.x) {
    x[0] += shake * kDx * unit();
    x[1] += shake * kDx * unit();
  }
  b.v.assign(b.x.size(), Vec3{0, 0, 0});
  s.bodies.push_back(b);
  return s;
}

double max_speed(StepView& s) {
  const auto vx = s.values("vx"), vy = s.values("vy");
  double m = 0;
  for (std::size_t i = 0; i < vx.size(); ++i) m = std::max(m, std::hypot(vx[i], vy[i]));
  return m;
}

}  // namespace

TEST_CASE("stability: a perturbed lattice at rest and unloaded stays exactly at rest", "[stability]") {
  // Density starts at rho0 (continuity form), so the disorder holds no
  // strain: every force is zero and must stay zero. A pass that made forces
  // out of particle disorder alone (a background pressure, a kernel-sum
  // normalisation, a correction that is not zero when AV is) moves particles.
  for (bool correction : {false, true}) {
    INFO("correction " << correction);
    auto sim = Simulation::create(block(0.1, correction, 0.0));
    sim->advance(200);
    CHECK(max_speed(sim->state()) == 0.0);
  }
}

TEST_CASE("stability: a perturbed lattice loaded by gravity on a wall stays at rest within the elastic bound",
          "[stability]") {
  // A block released unstressed on a rigid floor under gravity: the exact
  // elastic answer's largest particle speed is g H / c (the top falls freely
  // until the floor's compression wave, speed c, reaches it), after which it
  // oscillates about the static sag and AV damps it. Disorder makes SPH
  // gradients of the growing stress inexact (the E0 error, about
  // sigma / (rho dx) times the perturbation): that noise must stay within
  // the same bound and must not grow, where a tensile or pairing instability
  // would grow without bound.
  const double g = 100, c = std::sqrt((kK + 4.0 / 3.0 * kMu) / kRho0), bound = g * kH / c;
  for (bool correction : {false, true}) {
    INFO("correction " << correction);
    double v_early = 0, v_late = 0;
    auto sim = Simulation::create(block(0.1, correction, g));
    sim->add_hook(1, [&](StepView& s) {
      double& v = s.step() <= 1000 ? v_early : v_late;
      v = std::max(v, max_speed(s));
    });
    sim->run();
    INFO("max speed: first 1000 steps " << v_early << ", next 1000 " << v_late << " m/s; g H / c = " << bound);
    CHECK(v_early < 1.5 * bound);
    CHECK(v_late < v_early);
  }
}

TEST_CASE("stability: AV off with the correction on says there is nothing to correct and runs as AV off",
          "[stability][correction]") {
  test::RodsOptions o;
  o.n = 50;
  o.av = false;
  auto plain = Simulation::create(test::rods_scene(o));
  o.correction = true;
  auto corrected = Simulation::create(test::rods_scene(o));
  CHECK_THAT(corrected->describe(), Contains("there is no AV to correct, no correction pass"));
  CHECK(corrected->passes() == plain->passes());
  CHECK(corrected->fields() == plain->fields());
  plain->run();
  corrected->run();
  CHECK(corrected->state().step() == plain->state().step());
  CHECK(corrected->state().values("vx") == plain->state().values("vx"));  // bit for bit
  CHECK(corrected->state().total_energy() == plain->state().total_energy());
}

TEST_CASE("stability: 100,000 steps of a vibrating rod keep the total energy bounded", "[stability][conservation]") {
  // A free-free rod in its first mode, v = v0 cos(pi x / L), AV off: about
  // 650 periods at 20 particles. Leapfrog keeps a shadow energy, so the measured total
  // energy oscillates within a bounded O(dt^2) band; an integrator or
  // bookkeeping error of first order would drift linearly, making the second
  // half's worst drift about twice the first half's.
  const double L = 0.1, v0 = 1.0;
  const int n = 20;
  SceneSpec s;
  s.dim = 1;
  s.max_steps = 100000;
  s.cfl = 0.2;  // the band is about 1e-3 at cfl 0.3, 4e-4 here
  s.viscosity.enabled = false;
  MaterialSpec m;
  m.name = "al";
  m.rho0 = kRho0;
  m.eos.params.numbers["K"] = kK;
  s.materials.push_back(m);
  BodySpec b;
  b.name = "rod";
  b.dx = L / n;
  b.x = lattice_fill(*make_segment(0.0, L), 1, b.dx);
  for (const Vec3& x : b.x) b.v.push_back({v0 * std::cos(M_PI * x[0] / L), 0, 0});
  s.bodies.push_back(b);
  auto sim = Simulation::create(s);
  double e0 = -1, first = 0, second = 0;
  sim->add_hook(1, [&](StepView& v) {
    const double e = v.total_energy();
    if (e0 < 0) e0 = e;
    double& worst = v.step() <= 50000 ? first : second;
    worst = std::max(worst, std::abs(e / e0 - 1));
  });
  const RunStats r = sim->run();
  const double periods = r.t_final / (2 * L / std::sqrt(kK / kRho0));
  INFO("steps " << r.steps << ", " << periods << " periods; worst drift: first half " << first << ", second half "
                << second);
  REQUIRE(r.steps == 100000);
  CHECK(periods > 300);
  CHECK(std::max(first, second) < 1e-3);
  CHECK(second < 1.5 * first);
}

namespace {

// The option Simulation::create names for `m`, or "" if it accepts it.
std::string refused_option(const MaterialSpec& m) {
  test::RodsOptions o;
  o.n = 10;
  SceneSpec s = test::rods_scene(o);
  s.materials[0] = m;
  try {
    Simulation::create(s);
  } catch (const SceneError& e) {
    return e.option + ": " + e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("stability: a material that cannot work is refused before the run, naming the option", "[stability][eos]") {
  // Each of these gives no real, finite sound speed at rho0 (or no strength):
  // the time step and the viscosity would be NaN or zero from step one.
  MaterialSpec m = elastic_al();
  m.name = "bad";
  auto with = [&](auto change) {
    MaterialSpec c = m;
    change(c);
    return refused_option(c);
  };
  CHECK(with([](MaterialSpec&) {}).empty());
  CHECK_THAT(with([](MaterialSpec& c) { c.eos.params.numbers["K"] = 0; }), Contains("eos.K: material 'bad', linear EOS: K must be > 0, got 0"));
  CHECK_THAT(with([](MaterialSpec& c) { c.eos.params.numbers["K"] = -70e9; }), Contains("eos.K:"));
  CHECK_THAT(with([](MaterialSpec& c) { c.eos = EosSpec::of("mie-grueneisen", {{"C", -5240}, {"S", 1.4}, {"Gamma", 2.0}}); }), Contains("eos.C: "));
  CHECK_THAT(with([](MaterialSpec& c) { c.eos = EosSpec::of("mie-grueneisen", {{"C", 0}, {"S", 1.4}, {"Gamma", 2.0}}); }), Contains("eos.C: "));
  CHECK_THAT(with([](MaterialSpec& c) { c.eos = EosSpec::of("tait", {{"c0", 0}, {"gamma", 7}}); }),
             Contains("eos.c0: "));
  CHECK_THAT(with([](MaterialSpec& c) { c.eos = EosSpec::of("tait", {{"c0", -1480}, {"gamma", 7}}); }),
             Contains("eos.c0: "));
  CHECK_THAT(with([](MaterialSpec& c) { c.eos = EosSpec::of("ideal-gas", {{"gamma", 1}}); c.strength = {}; }),
             Contains("eos.gamma: "));
  CHECK_THAT(with([](MaterialSpec& c) { c.strength.params.numbers["mu"] = -26e9; }), Contains("strength.mu: "));
  CHECK_THAT(with([](MaterialSpec& c) { c.strength = StrengthSpec::of("von-mises", {{"mu", 26e9}, {"yield", 0}}); }),
             Contains("strength.yield: "));
  // Finite parameters whose sound speed is not: C^2 and K / rho0 overflow.
  CHECK_THAT(with([](MaterialSpec& c) { c.eos = EosSpec::of("mie-grueneisen", {{"C", 1e200}, {"S", 1.4}, {"Gamma", 2.0}}); }),
             Contains("eos.C: material 'bad': the EOS gives no finite, positive sound speed at rho0"));
  CHECK_THAT(with([](MaterialSpec& c) { c.rho0 = 1e-300; c.eos.params.numbers["K"] = 1e300; c.strength = {}; }),
             Contains("eos.K: material 'bad': the EOS gives no finite, positive sound speed at rho0"));
  CHECK_THAT(with([](MaterialSpec& c) { c.rho0 = 1e-200; c.strength.params.numbers["mu"] = 1e300; }),
             Contains("strength.mu: material 'bad': the shear modulus gives no finite sound speed at rho0"));
}
