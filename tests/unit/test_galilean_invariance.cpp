// Frame independence of the dissipation options: the asymmetric rods impact
// of test_correction_limiter.cpp run as it is and with every velocity raised
// by 5 km/s (a projectile's frame against the target's). The internal energy
// of each particle is a property of the material, not of the observer: every
// option must give the same final e in both frames, up to the round-off of
// positions that are 5 km/s x t further out. The conservative correction
// once booked its energy as v_i . <a_av>_i, each particle's own velocity:
// in the moving frame that put 5 km/s x <a_av> of energy in and out of
// single particles (a hypervelocity impact drove e negative with it).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "rods_scene.hpp"

using namespace sphlua;
using namespace sphlua::test;

namespace {
struct Frame {
  std::vector<double> e;  // final specific internal energy, by particle id
  double e_scale = 0;     // max |e|
};

Frame run(bool correction, CorrectionForm form, CorrectionLimiter limiter, double shift) {
  RodsOptions o;
  o.n = 100;
  o.correction = correction;
  SceneSpec s = rods_scene(o);
  // A fixed step: the CFL limit counts the particle speed, c + |v|, so the
  // moving frame would otherwise take smaller steps.
  s.dt = 0.2 * (o.L / o.n) / rods_c0(o);
  s.correction.form = form;
  s.correction.limiter = limiter;
  auto& right = s.bodies[1];
  right.x.resize(right.x.size() / 2);
  right.v.assign(right.x.size(), {0, 0, 0});
  for (auto& b : s.bodies)
    for (auto& v : b.v) v[0] += shift;
  auto sim = Simulation::create(s);
  sim->run();
  const auto& st = sim->state();
  const auto id = st.values("id"), e = st.values("e");
  Frame f;
  f.e.assign(e.size(), 0.0);
  for (std::size_t i = 0; i < e.size(); ++i) {
    f.e[static_cast<std::size_t>(id[i])] = e[i];
    f.e_scale = std::max(f.e_scale, std::abs(e[i]));
  }
  return f;
}

// max over particles of |e_moving - e_rest|, over max |e_rest|
double frame_error(bool correction, CorrectionForm form, CorrectionLimiter limiter) {
  const Frame rest = run(correction, form, limiter, 0.0);
  const Frame moving = run(correction, form, limiter, 5000.0);
  REQUIRE(rest.e.size() == moving.e.size());
  double worst = 0;
  for (std::size_t i = 0; i < rest.e.size(); ++i) worst = std::max(worst, std::abs(moving.e[i] - rest.e[i]));
  return worst / rest.e_scale;
}
}  // namespace

TEST_CASE("Galilean invariance: every dissipation option gives the same internal energy in a frame moving at 5 km/s",
          "[correction]") {
  const double av = frame_error(false, CorrectionForm::Paper, CorrectionLimiter::None);
  const double paper = frame_error(true, CorrectionForm::Paper, CorrectionLimiter::Shock);
  const double conservative = frame_error(true, CorrectionForm::Conservative, CorrectionLimiter::None);
  const double limited = frame_error(true, CorrectionForm::Conservative, CorrectionLimiter::Shock);
  INFO("AV alone " << av << ", paper " << paper << ", conservative " << conservative << ", conservative limited "
                   << limited);
  // Measured: every option 1e-11 (round-off of the shifted positions); the
  // conservative form when it booked v_i . <a_av>_i: 585 times the largest e
  // of the rest frame.
  CHECK(av < 1e-6);
  CHECK(paper < 1e-6);
  CHECK(conservative < 1e-6);
  CHECK(limited < 1e-6);
}
