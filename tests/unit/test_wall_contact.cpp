// Rigid planes with the contact logic of bodies (boundaries/wall_contact.hpp,
// docs/contact.md): a compression-only wall pushes a rod back and lets it go,
// wherever inside its first spacing the rod starts; a bonded wall (the old
// mirror) holds it; the force each plane exerts is the rod's momentum rate.
// The 1-D rod of P1 against a plane at x = 0: 1-D wave theory says it leaves
// after 2 L / c0 at the speed it came in at, and pushes with rho0 c0 v0 while
// in contact.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "physics/shock_indicator.hpp"
#include "rods_scene.hpp"
#include "test_support.hpp"

using namespace sphlua;
using namespace sphlua::test;

namespace {

// The left rod of P1 (n particles, AV as given) flying at +v0 onto the plane
// x = 0, its first particle `offset` spacings from it (0.5: its end on the plane).
SceneSpec rod_on_wall(PlaneKind kind, double offset = 0.5, bool av = false, int n = 50) {
  RodsOptions o;
  o.n = n;
  o.av = av;
  o.t_end_over_tc = 1.5;
  SceneSpec s = rods_scene(o);
  s.bodies.pop_back();
  const double dx = o.L / o.n;
  for (auto& x : s.bodies[0].x) x[0] -= (offset - 0.5) * dx;
  // the flight to the wall too
  s.t_end += (offset - 0.5) * dx / o.v0;
  PlaneSpec wall{"wall", {0, 0, 0}, {-1, 0, 0}, kind};
  s.planes.push_back(wall);
  return s;
}

struct Rebound {
  double v_out = 0;           // mean velocity at the end [m/s]
  double impulse = 0;         // time integral of the wall's force on the rod (x component)
  double dp = 0;              // momentum change of the rod over the run
  double plateau = 0;         // the mean wall force over the middle half of the contact
  double t_first = -1, t_last = -1;  // first and last step with a wall force
  double drift = 0;           // max |E / E0 - 1|
  double wall_heat = 0;       // time integral of the AV heat rate at the wall
  bool contact_at_end = true;
  std::vector<double> t, f;
};

Rebound run(const SceneSpec& s) {
  auto sim = Simulation::create(s);
  Rebound r;
  double E0 = 0, last_t = 0, last_f = 0, last_w = 0, p0 = 0;
  bool first = true;
  const double mass = 2700.0 * 0.1;
  sim->add_hook(1, [&](StepView& v) {
    const double f = v.wall_force(0, 0)[0];
    const double w = v.wall_av_power(0, 0);
    const double E = v.total_energy();
    if (first) { E0 = E; p0 = v.momentum(0)[0]; first = false; }
    // the leapfrog's forces act over the step that follows them: trapezoid rule
    r.impulse += 0.5 * (f + last_f) * (v.time() - last_t);
    r.wall_heat += 0.5 * (w + last_w) * (v.time() - last_t);
    last_t = v.time(); last_f = f; last_w = w;
    if (f != 0) { if (r.t_first < 0) r.t_first = v.time(); r.t_last = v.time(); }
    r.drift = std::max(r.drift, std::abs(E / E0 - 1));
    r.t.push_back(v.time());
    r.f.push_back(f);
  });
  sim->run();
  auto& st = sim->state();
  r.v_out = st.momentum(0)[0] / mass;
  r.dp = st.momentum(0)[0] - p0;
  r.contact_at_end = st.wall_contact(0, 0);
  // the force rings about the plateau (dispersion of the step wave): its
  // mean over the middle half of the contact
  const double t0 = r.t_first + 0.25 * (r.t_last - r.t_first), t1 = r.t_first + 0.75 * (r.t_last - r.t_first);
  double sum = 0, span = 0;
  for (std::size_t k = 1; k < r.t.size(); ++k)
    if (r.t[k - 1] >= t0 && r.t[k] <= t1) {
      sum += 0.5 * (r.f[k] + r.f[k - 1]) * (r.t[k] - r.t[k - 1]);
      span += r.t[k] - r.t[k - 1];
    }
  r.plateau = span > 0 ? sum / span : 0;
  return r;
}

constexpr double v0 = 10.0, rho0 = 2700.0;
const double c0 = std::sqrt(70e9 / rho0);
const double t_contact = 2 * 0.1 / c0;

}  // namespace

TEST_CASE("walls: a compression-only wall lets the rod go, a bonded wall holds it", "[walls][contact]") {
  const Rebound wall = run(rod_on_wall(PlaneKind::Wall));
  const Rebound bonded = run(rod_on_wall(PlaneKind::Bonded));
  INFO("wall: rod leaves at " << wall.v_out << " m/s; bonded: " << bonded.v_out << " m/s");
  // 1-D wave theory: back at -v0. SPH at 50 particles leaves 7 % of the
  // energy in the rod's ringing (measured: 3.8 % in speed; it converges
  // with the resolution, docs/contact.md)
  CHECK(wall.v_out == Approx(-v0).epsilon(0.05));
  CHECK(wall.v_out < -0.9 * v0);
  CHECK_FALSE(wall.contact_at_end);
  CHECK(wall.f.back() == 0.0);
  // after 2 L / c0 (the last step with a wall force: within 3 %)
  CHECK(wall.t_last - wall.t_first == Approx(t_contact).epsilon(0.03));
  // the bonded wall pulls the rod back: it leaves at a fraction of that, if at all
  CHECK(std::abs(bonded.v_out) < 0.3 * v0);
}

TEST_CASE("walls: a bonded wall is the old mirror, a symmetry plane the same continuation", "[walls][contact]") {
  // Both keep every ghost pair: their runs are bitwise alike.
  auto a = Simulation::create(rod_on_wall(PlaneKind::Bonded));
  auto b = Simulation::create(rod_on_wall(PlaneKind::Symmetry));
  a->advance(600);
  b->advance(600);
  CHECK(a->state().values("x") == b->state().values("x"));
  CHECK(a->state().values("vx") == b->state().values("vx"));
  CHECK(a->state().values("rho") == b->state().values("rho"));
}

TEST_CASE("walls: where the rod starts inside its first spacing does not change its rebound", "[walls][contact]") {
  // The wall closes when the rod's first particle comes within half a spacing
  // (its ghost within one): before that the ghosts, already inside the
  // kernel support, do nothing. Measured: rebound speeds within 1e-4 of
  // each other. The old mirror compressed the rod from 2.6 spacings away
  // and held the one starting half a spacing off.
  const Rebound half = run(rod_on_wall(PlaneKind::Wall, 0.5));
  const Rebound most = run(rod_on_wall(PlaneKind::Wall, 0.8));
  const Rebound full = run(rod_on_wall(PlaneKind::Wall, 1.0));
  INFO("rebound speeds " << half.v_out << ", " << most.v_out << ", " << full.v_out);
  CHECK(most.v_out == Approx(half.v_out).epsilon(1e-3));
  CHECK(full.v_out == Approx(half.v_out).epsilon(1e-3));
  CHECK(full.t_last - full.t_first == Approx(half.t_last - half.t_first).epsilon(0.01));
  // and no force before the touch: the full-spacing rod flies dx/2 first
  const double dx = 0.1 / 50;
  CHECK(full.t_first >= 0.5 * dx / v0 * (1 - 1e-6) - 1e-9);
}

TEST_CASE("walls: the wall force is the rod's momentum rate and the wave theory's rho0 c0 v0", "[walls][contact]") {
  const Rebound r = run(rod_on_wall(PlaneKind::Wall));
  INFO("impulse " << r.impulse << ", momentum change " << r.dp << ", plateau " << r.plateau << " against "
                  << rho0 * c0 * v0);
  // the plane's force is the only force on the rod
  CHECK(r.impulse == Approx(r.dp).epsilon(0.01));
  CHECK(-r.plateau == Approx(rho0 * c0 * v0).epsilon(0.05));
  // with AV off the rebound conserves energy (the leapfrog's bounded term;
  // measured 2.2e-4 at 50 particles, 1.1e-4 at 100)
  CHECK(r.drift < 5e-4);
}

TEST_CASE("walls: AV heats the wall's ghost pairs of a slow contact; the shock switch does not", "[walls][av]") {
  // The rod at 10 m/s compresses at xi = v0 / c0 ~ 2e-3 of a shock's rate.
  const Rebound off = run(rod_on_wall(PlaneKind::Wall, 0.5, false));
  SceneSpec av_scene = rod_on_wall(PlaneKind::Wall, 0.5, true);
  const Rebound av = run(av_scene);
  av_scene.viscosity.av_switch = AvSwitch::Shock;
  const Rebound shock = run(av_scene);
  const double ke0 = 0.5 * rho0 * 0.1 * v0 * v0;
  INFO("rebound: AV off " << off.v_out << ", AV " << av.v_out << ", AV + shock switch " << shock.v_out
                          << "; AV heat at the wall " << av.wall_heat / ke0 << " of KE0 (shock switch "
                          << shock.wall_heat / ke0 << ")");
  CHECK(std::abs(av.v_out) < std::abs(off.v_out) - 0.02 * v0);
  CHECK(std::abs(shock.v_out) > std::abs(off.v_out) - 0.005 * v0);
  CHECK(av.wall_heat > 0.01 * ke0);
  // measured: 0.23 of the constant AV's heat at the wall (0.6 % of KE0)
  CHECK(shock.wall_heat < 0.35 * av.wall_heat);
  CHECK(off.wall_heat == 0.0);
  // AV and its switches conserve total energy through the rebound
  CHECK(av.drift < 5e-4);
  CHECK(shock.drift < 5e-4);
}

TEST_CASE("shock indicator: zero in expansion, a fraction of one in slow compression, one without sound", "[av]") {
  const double rho = 1000, h = 1e-3, c = 100, xi0 = 0.05;
  CHECK(shock_weight(-5.0, rho, h, c, xi0) == 0.0);
  CHECK(shock_weight(0.0, rho, h, c, xi0) == 0.0);
  // div v = -drho/rho = -1e4 1/s: xi = 1e4 * 1e-3 / 100 = 0.1, f = 0.1 / 0.15
  CHECK(shock_weight(1e7, rho, h, c, xi0) == Approx(0.1 / 0.15).epsilon(1e-12));
  CHECK(shock_weight(1e7, rho, h, 0.0, xi0) == 1.0);
  CHECK(shock_weight(0.0, rho, h, 0.0, xi0) == 0.0);
}
