// Coulomb friction on a rigid wall plane (boundaries/wall_friction.hpp): a
// block sliding on a floor under gravity decelerates at mu g, stops where
// kinematics says, V0^2 / (2 mu g), and stays; the kinetic energy it loses is
// heat (total energy conserved) and is reported as friction_power.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"
#include "test_support.hpp"

using namespace sphlua;

namespace {

constexpr double g = 1000.0, V0 = 2.0, dx = 0.01;

// A 0.2 m x 0.05 m elastic block (c = 300 m/s: its settling under gravity
// rings at ~0.7 ms, far below the 10 ms slide) on the floor y = 0.
SceneSpec sliding_block(double mu) {
  SceneSpec s;
  s.dim = 2;
  s.gravity = {0, -g, 0};
  // K + 4 mu / 3 = rho c^2 with c = 300 m/s
  s.materials.push_back(test::elastic("block", 1000, 4.5e7, 3.375e7));
  BodySpec b;
  b.name = "block";
  b.dx = dx;
  b.x = lattice_fill(*make_rectangle({0, 0, 0}, {0.2, 0.05, 0}), 2, dx);
  b.v.assign(b.x.size(), {V0, 0, 0});
  s.bodies.push_back(b);
  PlaneSpec floor{"floor", {0, 0, 0}, {0, 1, 0}, PlaneKind::Wall};
  floor.friction = mu;
  s.planes.push_back(floor);
  return s;
}

struct Track {
  std::vector<double> t, vx, x, energy;
  double heat = 0;  // time integral of the friction power
};

Track run(SceneSpec s, double t_end) {
  s.t_end = t_end;
  auto sim = Simulation::create(s);
  Track tr;
  double last_t = 0, last_power = 0;
  const bool friction = s.planes[0].friction > 0;
  sim->add_hook(1, [&](StepView& v) {
    const std::vector<double> m = v.values("m"), y = v.values("y");
    double pe = 0, mass = 0;
    for (std::size_t i = 0; i < m.size(); ++i) { pe += m[i] * g * y[i]; mass += m[i]; }
    tr.t.push_back(v.time());
    tr.vx.push_back(v.momentum()[0] / mass);
    tr.x.push_back(v.reduce("x", Reduce::Mean));
    tr.energy.push_back(v.kinetic_energy() + v.internal_energy() + pe);
    if (friction) {
      const double p = v.reduce("friction_power", Reduce::Sum);
      tr.heat += 0.5 * (p + last_power) * (v.time() - last_t);
      last_power = p;
    }
    last_t = v.time();
  });
  sim->run();
  return tr;
}

}  // namespace

TEST_CASE("wall friction: a sliding block decelerates at mu g and stops where kinematics says", "[walls][friction]") {
  const double mu = 0.2, a = mu * g, T = V0 / a, d = V0 * V0 / (2 * a);  // 10 ms, 10 mm
  const Track tr = run(sliding_block(mu), 1.5 * T);
  // deceleration: least-squares slope of the mean velocity over the middle of the slide
  double st = 0, sv = 0, stt = 0, stv = 0, k = 0;
  for (std::size_t i = 0; i < tr.t.size(); ++i)
    if (tr.t[i] > 0.2 * T && tr.t[i] < 0.8 * T) {
      st += tr.t[i]; sv += tr.vx[i]; stt += tr.t[i] * tr.t[i]; stv += tr.t[i] * tr.vx[i]; ++k;
    }
  const double slope = (k * stv - st * sv) / (k * stt - st * st);
  const double travel = tr.x.back() - tr.x.front();
  const double ke0 = 0.5 * V0 * V0 * (1000 * 0.2 * 0.05);
  INFO("slope " << slope << " (-mu g = " << -a << "), travel " << travel << " (V0^2/(2 mu g) = " << d << "), final vx "
                << tr.vx.back() << ", friction heat " << tr.heat << " of KE0 " << ke0 << ", energy drift "
                << tr.energy.back() - tr.energy.front());
  CHECK(slope == Approx(-a).epsilon(0.03));
  CHECK(travel == Approx(d).epsilon(0.04));
  // at rest and not sliding back: friction holds, it does not push
  CHECK(std::abs(tr.vx.back()) < 0.01 * V0);
  double vmin = 0;
  for (double v : tr.vx) vmin = std::min(vmin, v);
  CHECK(vmin > -0.02 * V0);  // the block rings elastically once stopped: static friction answers it
  // the kinetic energy went into heat: total (kinetic + internal + potential) is conserved
  // to 2 % of what friction took, which is the whole initial kinetic energy
  CHECK(tr.heat == Approx(ke0).epsilon(0.03));
  CHECK(std::abs(tr.energy.back() - tr.energy.front()) < 0.02 * ke0);
}

TEST_CASE("wall friction: frictionless, the block keeps sliding", "[walls][friction]") {
  const Track tr = run(sliding_block(0.0), 0.005);
  CHECK(tr.vx.back() == Approx(V0).epsilon(0.005));
}

TEST_CASE("wall friction: mu = 0 on a plane in a friction scene is bitwise frictionless", "[walls][friction]") {
  // The floor has mu = 0; a ceiling far above has friction, so the friction
  // pass runs (and must add exact zeros at the floor).
  SceneSpec plain = sliding_block(0.0), with = plain;
  PlaneSpec ceiling{"ceiling", {0, 1.0, 0}, {0, -1, 0}, PlaneKind::Wall};
  ceiling.friction = 0.5;
  plain.planes.push_back(ceiling);
  plain.planes.back().friction = 0.0;
  with.planes.push_back(ceiling);
  plain.max_steps = with.max_steps = 200;
  auto a = Simulation::create(plain), b = Simulation::create(with);
  const auto pa = a->passes(), pb = b->passes();
  CHECK(std::find(pa.begin(), pa.end(), "wall_friction") == pa.end());
  CHECK(std::find(pb.begin(), pb.end(), "wall_friction") != pb.end());
  a->run();
  b->run();
  for (const char* f : {"x", "y", "vx", "vy", "rho", "e"}) {
    INFO(f);
    CHECK(a->state().values(f) == b->state().values(f));
  }
}
