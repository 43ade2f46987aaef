// Rigid planes by mirror ghosts: a rod on a frictionless wall is, particle
// for particle, the left half of the symmetric two-rod continuum problem.
#include <catch2/catch.hpp>

#include "rods_scene.hpp"
#include "test_support.hpp"

using namespace sphlua;
using namespace sphlua::test;

namespace {
double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b, double scale) {
  REQUIRE(a.size() == b.size());
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]) / scale);
  return d;
}
}  // namespace

TEST_CASE("walls: a rod on a free-slip plane mirrors the two-rod continuum", "[walls]") {
  // AV off, constant AV, and each AV switch: a switch's per-particle alpha
  // must reach the ghosts too (before, they kept alpha = 0 and the wall's
  // pairs had half the viscosity)
  struct Case { bool av; AvSwitch sw; };
  for (const Case c : {Case{false, AvSwitch::None}, Case{true, AvSwitch::None}, Case{true, AvSwitch::MorrisMonaghan},
                       Case{true, AvSwitch::Balsara}}) {
    const bool av = c.av;
    const AvSwitch sw = c.sw;
    RodsOptions o;
    o.n = 100;
    o.av = av;
    o.contact = ContactMode::Continuum;
    SceneSpec two = rods_scene(o);
    two.viscosity.av_switch = sw;
    two.dt = 2e-8;
    SceneSpec wall = two;
    wall.bodies.pop_back();
    wall.planes.push_back({"wall", {0, 0, 0}, {-1, 0, 0}, PlaneKind::Symmetry});
    auto a = Simulation::create(two), b = Simulation::create(wall);
    a->advance(800);  // 0.8 L / c0: the wave is past the middle of the rod
    b->advance(800);
    const Selection left{0, 0, -1};
    auto& sa = a->state();
    auto& sb = b->state();
    INFO("AV " << av << ", switch " << static_cast<int>(sw));
    // Balsara's alpha follows each step's div v, particle noise included,
    // and so amplifies the round-off of the two scenes' different summation
    // orders (measured 4e-8 in vx); half-AV wall pairs would differ by 1e-2
    const double loose = sw == AvSwitch::Balsara ? 1e3 : 1.0;
    CHECK(max_rel_diff(sa.values("x", left), sb.values("x", left), o.L) < 1e-12 * loose);
    CHECK(max_rel_diff(sa.values("vx", left), sb.values("vx", left), o.v0) < 1e-9 * loose);
    CHECK(max_rel_diff(sa.values("rho", left), sb.values("rho", left), o.rho0) < 1e-12 * loose);
    // and the wall really stops the rod: the half next to it is near rest
    // under the plateau stress -rho0 c0 v0
    const Selection near{0, o.n / 2, o.n / 2};
    CHECK(std::abs(sb.reduce("vx", Reduce::Mean, near)) < 0.05 * o.v0);
    const double sig = o.rho0 * rods_c0(o) * o.v0;
    CHECK(sb.reduce("sigma_xx", Reduce::Mean, near) == Approx(-sig).epsilon(0.05));
  }
}

TEST_CASE("walls: nothing crosses a plane in a 2-D impact", "[walls]") {
  // A block at 200 m/s onto the plane y = 0: no particle ends up behind it.
  SceneSpec s;
  s.dim = 2;
  s.t_end = 2e-5;
  s.materials.push_back(steel(0.6e9));
  BodySpec b;
  b.name = "block";
  b.dx = 0.5e-3;
  b.x = lattice_fill(*make_rectangle({-5e-3, 0, 0}, {5e-3, 10e-3, 0}), 2, b.dx);
  b.v.assign(b.x.size(), {0, -200, 0});
  s.bodies.push_back(b);
  s.planes.push_back({"floor", {0, 0, 0}, {0, 1, 0}, PlaneKind::Wall});
  auto sim = Simulation::create(s);
  double ymin = 1;
  sim->add_hook(1, [&](StepView& v) { ymin = std::min(ymin, v.reduce("y", Reduce::Min)); });
  sim->run();
  CHECK(ymin >= 0.0);
  // and the block has been stopped and flattened: its mean vertical velocity
  // is a small fraction of the impact speed
  CHECK(std::abs(sim->state().reduce("vy", Reduce::Mean)) < 100.0);
}
