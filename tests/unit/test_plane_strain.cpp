// 2-D plane strain keeps S_zz as a real unknown, and fixed particles hold
// their prescribed motion while acting on the others.
#include <catch2/catch.hpp>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"
#include "test_support.hpp"

using namespace sphlua;

using namespace sphlua::test;

TEST_CASE("plane strain: uniaxial straining builds S_zz = -(S_xx + S_yy)", "[strength][plane-strain]") {
  // v_x = -k x, v_y = 0: L = diag(-k, 0, 0), dev D = diag(-2k/3, k/3, k/3), so
  // after time t: S_xx = -4 mu k t / 3, S_yy = S_zz = 2 mu k t / 3. A 2-D code
  // that drops S_zz would give S_yy = -S_xx instead.
  auto sim = Simulation::create(straining_block(steel(1e30, "elastic")));
  const double k = 100.0;  // 1/s, straining_block's rate
  sim->advance(20);
  auto& st = sim->state();
  const double t = st.time(), mu = 80e9;
  // an interior particle: the one nearest the centre. 2 %: the lattice
  // gradient of the cubic spline at hdx 1.3 is that far from exact.
  const Selection one = centre_particle(st);
  const double sxx = st.reduce("s_xx", Reduce::Mean, one), syy = st.reduce("s_yy", Reduce::Mean, one),
               szz = st.reduce("s_zz", Reduce::Mean, one);
  const double ref = 2 * mu * k * t / 3;
  INFO("S_xx " << sxx << " S_yy " << syy << " S_zz " << szz << " reference 2 mu k t/3 = " << ref);
  CHECK(sxx == Approx(-2 * ref).epsilon(0.02));
  CHECK(syy == Approx(ref).epsilon(0.02));
  CHECK(szz == Approx(ref).epsilon(0.02));
  CHECK(std::abs(sxx + syy + szz) < 1e-9 * ref);
}

TEST_CASE("fixed particles keep their prescribed motion and push back", "[boundary]") {
  // A 1-D rod flies at 5 m/s onto a fixed block: the block does not move, the
  // rod rebounds (mean velocity reverses sign).
  SceneSpec s;
  s.dim = 1;
  s.t_end = 4 * 0.05 / std::sqrt(70e9 / 2700);
  s.viscosity.enabled = true;
  MaterialSpec al;
  al.name = "al";
  al.rho0 = 2700;
  al.eos.params.numbers["K"] = 70e9;
  s.materials.push_back(al);
  BodySpec rod, wall;
  rod.name = "rod";
  rod.dx = wall.dx = 0.05 / 100;
  rod.x = lattice_fill(*make_segment(-0.05, 0.0), 1, rod.dx);
  rod.v.assign(rod.x.size(), {5.0, 0, 0});
  wall.name = "wall";
  wall.fixed = true;
  wall.x = lattice_fill(*make_segment(0.0, 0.005), 1, wall.dx);
  wall.v.assign(wall.x.size(), {0, 0, 0});
  s.bodies = {rod, wall};
  auto sim = Simulation::create(s);
  const auto x0 = sim->state().values("x", {1, 0, -1});
  sim->run();
  auto& st = sim->state();
  CHECK(st.values("x", {1, 0, -1}) == x0);
  CHECK(st.reduce("vx", Reduce::Max, {1, 0, -1}) == 0.0);
  const double v_rod = st.momentum(0)[0] / (2700 * 0.05);
  INFO("rod mean velocity after impact " << v_rod);
  CHECK(v_rod < -4.0);
}

TEST_CASE("volume-form continuity: same rods physics, exact for uniform mass", "[continuity]") {
  // With equal masses and densities near rho0 the two forms differ only by
  // rho_i / rho_j - 1 = O(strain): the rods' contact stress agrees to 0.1 %.
  SceneSpec s;
  s.dim = 1;
  s.dt = 2e-8;
  s.max_steps = 500;
  MaterialSpec al;
  al.name = "al";
  al.rho0 = 2700;
  al.eos.params.numbers["K"] = 70e9;
  s.materials.push_back(al);
  BodySpec rod;
  rod.name = "rod";
  rod.dx = 0.1 / 100;
  rod.x = lattice_fill(*make_segment(-0.1, 0.0), 1, rod.dx);
  rod.v.assign(rod.x.size(), {10.0, 0, 0});
  s.bodies = {rod};
  s.planes.push_back({"wall", {0, 0, 0}, {-1, 0, 0}, PlaneKind::FreeSlip});
  auto a = Simulation::create(s);
  s.volume_continuity = true;
  auto b = Simulation::create(s);
  a->advance(500);
  b->advance(500);
  const Selection near{0, 60, 40};
  const double sa = a->state().reduce("sigma_xx", Reduce::Mean, near);
  const double sb = b->state().reduce("sigma_xx", Reduce::Mean, near);
  CHECK(sb == Approx(sa).epsilon(1e-3));
  CHECK(sb != sa);  // and the option really changes the computation
  CHECK(b->describe().find("volume form") != std::string::npos);
  CHECK(a->describe().find("volume form") == std::string::npos);
}

TEST_CASE("volume form at a density jump of 20: energy conserved, transmitted stress right", "[continuity][energy]") {
  // A heavy rod (20 rho0, same K) bonded to a light one at rest, the heavy
  // one moving at v0. The volume-form continuity with its own momentum form
  // (sigma_i + sigma_j)/(rho_i rho_j) conserves energy; pairing it with the
  // sigma/rho^2 momentum created energy here (particles at 47x v0). The
  // interface velocity from 1-D wave theory: Z1 v0 / (Z1 + Z2), Z = rho c.
  const double rho = 7850, K = 1.667e11, ratio = 20, v0 = 10;
  SceneSpec s;
  s.dim = 1;
  s.cfl = 0.3;
  s.t_end = 1.5e-5;  // the light rod's wave has not reached its far end (0.1 m / 4600 m/s = 2.2e-5 s)
  s.contact = ContactMode::Continuum;
  s.volume_continuity = true;
  s.viscosity.enabled = false;
  MaterialSpec light, heavy;
  light.name = "light";
  light.rho0 = rho;
  light.eos.params.numbers["K"] = K;
  heavy = light;
  heavy.name = "heavy";
  heavy.rho0 = ratio * rho;
  s.materials = {heavy, light};
  const double dx = 0.1 / 200;
  BodySpec h, l;
  h.name = "heavy";
  h.material = 0;
  h.dx = dx;
  h.x = lattice_fill(*make_segment(-0.1, 0.0), 1, dx);
  h.v.assign(h.x.size(), {v0, 0, 0});
  l.name = "light";
  l.material = 1;
  l.dx = dx;
  l.x = lattice_fill(*make_segment(0.0, 0.1), 1, dx);
  l.v.assign(l.x.size(), {0, 0, 0});
  s.bodies = {h, l};
  auto sim = Simulation::create(s);
  double e0 = -1, drift = 0;
  sim->add_hook(1, [&](StepView& v) {
    if (e0 < 0) e0 = v.total_energy();
    drift = std::max(drift, std::abs(v.total_energy() / e0 - 1));
  });
  sim->run();
  const double Z1 = ratio * rho * std::sqrt(K / (ratio * rho)), Z2 = rho * std::sqrt(K / rho);
  const double v_interface = Z1 * v0 / (Z1 + Z2);
  // the light rod's particles behind the front, away from the interface
  const double v_light = sim->state().reduce("vx", Reduce::Mean, {1, 10, 60});
  const double vmax = sim->state().reduce("vx", Reduce::Max);
  INFO("energy drift " << drift << ", light rod velocity " << v_light << " (theory " << v_interface << "), max vx " << vmax);
  CHECK(drift < 1e-4);
  CHECK(v_light == Approx(v_interface).epsilon(0.03));
  CHECK(vmax < 1.5 * v0);
  CHECK(sim->describe().find("(sigma_i + sigma_j)/(rho_i rho_j)") != std::string::npos);
}
