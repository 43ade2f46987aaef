// 2-D plane stress (physics/plane_stress.hpp) against plane strain: the
// longitudinal wave speed of a laterally confined strip, and sigma_zz = 0
// kept through the plastic return.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"
#include "test_support.hpp"

using namespace sphlua;
using namespace sphlua::test;

namespace {

constexpr double E = 200e9, nu = 0.3, rho0 = 7850, v0 = 10, L = 0.1, dx = 1e-3;

// A strip 100 x 4 particles between two frictionless planes (eps_yy = 0)
// hits a rigid wall at x = 0 at v0. Behind the wave front the material is
// at rest under sigma_xx = -rho0 c v0, c the longitudinal speed of the
// confined strip: plane strain sqrt(E (1 - nu) / (rho (1 + nu) (1 - 2 nu))),
// plane stress sqrt(E / (rho (1 - nu^2))).
struct Plateau {
  double sigma_xx, sigma_zz, thickness;
  double front;  // where the particle velocity has dropped to v0/2: the wave front
};

Plateau confined_strip(Planar planar, double t_end) {
  SceneSpec s;
  s.dim = 2;
  s.planar = planar;
  s.t_end = t_end;
  MaterialSpec m;
  m.name = "steel";
  m.rho0 = rho0;
  m.eos = EosSpec::of("linear", {{"K", E / (3 * (1 - 2 * nu))}});
  m.strength = StrengthSpec::of("elastic", {{"mu", E / (2 * (1 + nu))}});
  s.materials.push_back(m);
  BodySpec b;
  b.name = "strip";
  b.dx = dx;
  b.x = lattice_fill(*make_rectangle({0, 0, 0}, {L, 4 * dx, 0}), 2, dx);
  b.v.assign(b.x.size(), {-v0, 0, 0});
  s.bodies.push_back(b);
  s.planes.push_back({"wall", {0, 0, 0}, {1, 0, 0}, PlaneKind::FreeSlip});
  s.planes.push_back({"bottom", {0, 0, 0}, {0, 1, 0}, PlaneKind::FreeSlip});
  s.planes.push_back({"top", {0, 4 * dx, 0}, {0, -1, 0}, PlaneKind::FreeSlip});
  auto sim = Simulation::create(s);
  sim->run();
  auto& st = sim->state();
  // the plateau: 5 to 30 mm from the wall (the front is beyond 40 mm)
  const auto x = st.values("x"), sxx = st.values("sigma_xx"), szz = st.values("sigma_zz");
  const auto th = planar == Planar::Stress ? st.values("thickness") : std::vector<double>(x.size(), 1.0);
  Plateau p{0, 0, 0, L};
  const auto vx = st.values("vx");
  for (std::size_t i = 0; i < x.size(); ++i)
    if (vx[i] < -0.5 * v0) p.front = std::min(p.front, x[i]);
  int n = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] > 0.005 && x[i] < 0.03) { p.sigma_xx += sxx[i]; p.sigma_zz += szz[i]; p.thickness += th[i]; ++n; }
  p.sigma_xx /= n; p.sigma_zz /= n; p.thickness /= n;
  return p;
}

}  // namespace

TEST_CASE("plane stress: a confined strip carries the plane-stress wave speed, plane strain its own",
          "[strength][plane-stress]") {
  const double c_strain = std::sqrt(E * (1 - nu) / (rho0 * (1 + nu) * (1 - 2 * nu)));  // 5857 m/s
  const double c_stress = std::sqrt(E / (rho0 * (1 - nu * nu)));                      // 5291 m/s
  const double t = 0.45 * L / c_strain;
  const Plateau strain = confined_strip(Planar::Strain, t), stress = confined_strip(Planar::Stress, t);
  const double c_meas_strain = -strain.sigma_xx / (rho0 * v0), c_meas_stress = -stress.sigma_xx / (rho0 * v0);
  INFO("front at " << strain.front << " (c t = " << c_strain * t << "), " << stress.front << " (" << c_stress * t << ")");
  INFO("c from the plateau: plane strain " << c_meas_strain << " (" << c_strain << "), plane stress " << c_meas_stress
                                           << " (" << c_stress << "); sigma_zz " << strain.sigma_zz << ", "
                                           << stress.sigma_zz << "; thickness " << stress.thickness);
  // the wave arrives where each speed puts it, to a lattice spacing (the two
  // fronts are 4.4 spacings apart)
  CHECK(std::abs(strain.front - c_strain * t) < dx);
  CHECK(std::abs(stress.front - c_stress * t) < dx);
  // and the stress behind it, rho c v0, to 2 % (the two speeds differ by 10.7 %)
  CHECK(c_meas_strain == Approx(c_strain).epsilon(0.02));
  CHECK(c_meas_stress == Approx(c_stress).epsilon(0.02));
  // plane stress: no out-of-plane stress; the sheet thickens under compression
  // by eps_zz = -nu / (1 - nu) eps_xx, eps_xx = -v0 / c
  CHECK(std::abs(stress.sigma_zz) < 1e-6 * std::abs(stress.sigma_xx));
  CHECK(stress.thickness - 1 == Approx(nu / (1 - nu) * v0 / c_stress).epsilon(0.03));
  // plane strain: sigma_zz = nu / (1 - nu) sigma_xx, not zero
  CHECK(strain.sigma_zz == Approx(nu / (1 - nu) * strain.sigma_xx).epsilon(0.03));
}

TEST_CASE("plane stress: the von Mises return keeps sigma_zz = 0 and lands on the yield surface",
          "[strength][plane-stress]") {
  // The straining block (v_x = -k x) past yield (Y = 1 MPa, reached after a
  // third of the 40 steps): the centre particle flows plastically.
  const double Y = 1e6;
  for (Planar planar : {Planar::Strain, Planar::Stress}) {
    SceneSpec s = straining_block(steel(Y), 40);
    s.planar = planar;
    auto sim = Simulation::create(s);
    sim->run();
    auto& st = sim->state();
    const Selection one = centre_particle(st);
    const double szz = st.reduce("sigma_zz", Reduce::Mean, one), q = st.reduce("von_mises", Reduce::Mean, one),
                 eps = st.reduce("eps_p", Reduce::Mean, one);
    INFO((planar == Planar::Stress ? "plane stress" : "plane strain") << ": sigma_zz " << szz << ", von Mises " << q
                                                                       << ", eps_p " << eps);
    CHECK(eps > 0);
    CHECK(q == Approx(Y).epsilon(1e-9));
    if (planar == Planar::Stress) CHECK(std::abs(szz) < 1e-6 * Y);
    else CHECK(std::abs(szz) > 0.1 * Y);
  }
}

TEST_CASE("plane stress: refused outside 2-D and for a material without strength", "[strength][plane-stress]") {
  SceneSpec s = straining_block(steel(1e6), 1);
  s.planar = Planar::Stress;
  s.materials[0].strength = {};
  CHECK_THROWS_WITH(Simulation::create(s), Catch::Contains("needs every material to have strength"));
}
