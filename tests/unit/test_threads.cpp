// Threads: a run's state must not depend on the schedule. Two elastic-plastic
// discs hitting each other next to a mirror wall, with every pair pass
// switched on (AV, correction, artificial stress, XSPH, compression-only
// contact), run on 1 and on 2 threads.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"
#include "parallel/threads.hpp"
#include "test_support.hpp"

using namespace sphlua;

namespace {

constexpr double kDiscRadius = 5e-3, kDiscDx = 0.25e-3;

SceneSpec busy_scene() {
  SceneSpec s;
  s.dim = 2;
  s.hdx = 1.3;
  s.cfl = 0.3;
  s.max_steps = 40;
  s.viscosity.enabled = true;
  s.correction.kind = CorrectionKind::ShawReid;
  s.artificial_stress.enabled = true;
  s.artificial_stress.eps = 0.3;
  s.xsph.enabled = true;
  s.contact = ContactMode::CompressionOnly;
  s.materials.push_back(sphlua::test::steel(0.6e9));
  const Vec3 ca{-kDiscRadius, 0, 0}, cb{kDiscRadius, 1.3e-3, 0};  // surfaces 0.08 mm apart: contact at once
  BodySpec a;
  a.name = "left";
  a.dx = kDiscDx;
  a.x = lattice_fill(*make_disc(ca, kDiscRadius), 2, kDiscDx);
  a.v.assign(a.x.size(), Vec3{200.0, 0, 0});
  BodySpec b = a;
  b.name = "right";
  b.x = lattice_fill(*make_disc(cb, kDiscRadius), 2, kDiscDx, Vec3{cb[0] - kDiscRadius + 0.31 * kDiscDx, cb[1] - kDiscRadius + 0.17 * kDiscDx, 0});
  b.v.assign(b.x.size(), Vec3{-200.0, -50.0, 0});
  s.bodies = {a, b};
  PlaneSpec wall;  // just below the discs: mirror ghosts take part
  wall.name = "wall";
  wall.point = {0, -kDiscRadius - 0.6 * kDiscDx, 0};
  wall.normal = {0, 1, 0};
  s.planes = {wall};
  return s;
}

struct State {
  std::vector<std::vector<double>> fields;
  long particles = 0;
};

State run_with(int threads, double skin = 0.2, IntegratorKind integrator = IntegratorKind::Leapfrog, long steps = 40) {
  set_threads(threads);
  SceneSpec s = busy_scene();
  s.neighbour_skin = skin;
  s.integrator = integrator;
  auto sim = Simulation::create(s);
  sim->advance(steps);
  State out;
  auto& v = sim->state();
  out.particles = v.particle_count();
  for (const char* f : {"x", "y", "vx", "vy", "rho", "e", "p", "s_xx", "s_xy", "eps_p", "ax", "ay"})
    out.fields.push_back(v.values(f));
  set_threads(1);
  return out;
}

// max over fields of max_i |a_i - b_i| / max_i |b_i|
double relative_difference(const State& a, const State& b) {
  double worst = 0;
  for (std::size_t f = 0; f < a.fields.size(); ++f) {
    double scale = 0, diff = 0;
    for (std::size_t i = 0; i < a.fields[f].size(); ++i) {
      scale = std::max(scale, std::abs(b.fields[f][i]));
      diff = std::max(diff, std::abs(a.fields[f][i] - b.fields[f][i]));
    }
    worst = std::max(worst, scale > 0 ? diff / scale : diff);
  }
  return worst;
}

// 1 against 2 threads to round-off, two 2-thread runs bitwise, on a state
// where the discs have met (one still equal to the start would pass trivially)
void check_agreement(const State& one, const State& two, const State& again) {
  REQUIRE(one.particles > 2000);  // enough for the loops to be split
  double emax = 0;
  for (double v : one.fields[5]) emax = std::max(emax, std::abs(v));
  INFO("max |e| = " << emax);
  REQUIRE(emax > 1.0);
  CHECK(relative_difference(one, two) < 1e-12);
  REQUIRE(two.fields.size() == again.fields.size());
  for (std::size_t f = 0; f < two.fields.size(); ++f) CHECK(two.fields[f] == again.fields[f]);
}

}  // namespace

TEST_CASE("threads: 1 and 2 threads agree to round-off, two 2-thread runs bitwise", "[threads]") {
  if (!threads_available()) { WARN("built without OpenMP: nothing to compare"); return; }
  const State one = run_with(1), two = run_with(2), again = run_with(2);
  check_agreement(one, two, again);
}

// The predictor-corrector's own loops (predictor, corrector, the saved
// state) are threaded too, and so is the guards' scan after each step.
TEST_CASE("threads: the predictor-corrector, 1 and 2 threads agree to round-off, two 2-thread runs bitwise", "[threads]") {
  if (!threads_available()) { WARN("built without OpenMP: nothing to compare"); return; }
  const auto pc = IntegratorKind::PredictorCorrector;
  const State one = run_with(1, 0.2, pc, 40), two = run_with(2, 0.2, pc, 40), again = run_with(2, 0.2, pc, 40);
  check_agreement(one, two, again);
}

TEST_CASE("neighbours: the Verlet list gives the state of a fresh search every step", "[threads][pairs]") {
  // same pairs, summed in another order (the candidate grid differs): round-off only
  const double d = relative_difference(run_with(1, 0.2), run_with(1, 0.0));
  CHECK(d < 1e-9);
}
