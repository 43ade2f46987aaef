// Deviatoric strength, docs/formulation.md section 4: von Mises radial return and
// the Jaumann-rate update (rigid rotation, order of accuracy, elastic rate),
// and, through the engine, the Jaumann solution of homogeneous simple shear.
#include <catch2/catch.hpp>

#include <Eigen/LU>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"
#include "materials/strength.hpp"
#include "test_support.hpp"

using namespace sphlua;

namespace {

// A symmetric, traceless, fully populated deviatoric stress [Pa].
Mat3 sample_deviator() {
  Mat3 S;
  S << 3.0, 1.2, -0.7,
       1.2, -1.0, 0.4,
      -0.7, 0.4, -2.0;
  return 1e8 * S;
}

Mat3 rot_z(double a) {
  Mat3 R;
  R << std::cos(a), -std::sin(a), 0,
       std::sin(a), std::cos(a), 0,
       0, 0, 1;
  return R;
}

// Rigid rotation about z at rate omega: v = omega e_z x r, L = dv/dx.
Mat3 spin_z(double omega) {
  Mat3 L;
  L << 0, -omega, 0,
       omega, 0, 0,
       0, 0, 0;
  return L;
}

Mat3 rotate_by_jaumann(const Mat3& S0, double omega, double angle, int n) {
  const double dt = angle / omega / n;
  Mat3 S = S0;
  for (int k = 0; k < n; ++k) S = jaumann_update(S, spin_z(omega), 80e9, dt);
  return S;
}

}  // namespace

TEST_CASE("strength: radial return puts S on the yield surface, direction kept", "[strength]") {
  const double mu = 80e9, Y = 0.6e9;
  const Mat3 dir = sample_deviator();
  // von_mises = sqrt(3/2 S:S)
  CHECK(von_mises(dir) == Approx(std::sqrt(1.5 * (dir.array() * dir.array()).sum())).epsilon(1e-15));
  const Mat3 S0 = dir * (2 * Y / von_mises(dir));
  REQUIRE(von_mises(S0) == Approx(2 * Y).epsilon(1e-14));
  Mat3 S = S0;
  const double deps = radial_return(S, mu, Y);
  CHECK(std::abs(von_mises(S) - Y) / Y < 1e-12);
  CHECK((S - 0.5 * S0).norm() < 1e-14 * S0.norm());  // same direction, half the size
  CHECK(std::abs(S.trace()) < 1e-12 * Y);
  CHECK(deps == Approx((2 * Y - Y) / (3 * mu)).epsilon(1e-12));

  // linear hardening H: q_trial - 3 mu deps = Y + H deps, so deps = (q - Y) / (3 mu + H)
  // and S lands on the hardened surface Y + H deps
  const double H = 2e9;
  Mat3 Sh = S0;
  const double deps_h = radial_return(Sh, mu, Y, H);
  CHECK(deps_h == Approx(Y / (3 * mu + H)).epsilon(1e-12));
  CHECK(std::abs(von_mises(Sh) - (Y + H * deps_h)) / Y < 1e-12);
  CHECK((Sh / von_mises(Sh) - S0 / von_mises(S0)).norm() < 1e-14 * S0.norm() / von_mises(S0));

  // below the yield surface nothing happens
  const Mat3 Se = dir * (0.9 * Y / von_mises(dir));
  Mat3 S1 = Se;
  CHECK(radial_return(S1, mu, Y) == 0.0);
  CHECK(S1 == Se);
}

TEST_CASE("strength: Jaumann rate rotates S with a rigid rotation (R S0 R^T), second order", "[strength]") {
  const Mat3 S0 = sample_deviator();
  const double omega = 1.0e4;  // rad/s, counter-clockwise about +z
  const double angle = std::numbers::pi / 2;
  const Mat3 R = rot_z(angle);
  const Mat3 expect = R * S0 * R.transpose();
  const Mat3 wrong_way = R.transpose() * S0 * R;  // what a sign error in the spin terms gives

  const Mat3 S1 = rotate_by_jaumann(S0, omega, angle, 1000);
  const Mat3 S2 = rotate_by_jaumann(S0, omega, angle, 2000);
  const double err1 = (S1 - expect).norm() / S0.norm();
  const double err2 = (S2 - expect).norm() / S0.norm();
  INFO("relative error N = 1000: " << err1 << ", N = 2000: " << err2 << ", ratio " << err2 / err1);
  CHECK(err1 < 1e-5);
  CHECK(err2 / err1 < 0.3);  // second order: 0.25
  // the test can tell the two directions apart
  REQUIRE((wrong_way - expect).norm() / S0.norm() > 0.5);

  // invariants
  const double t2 = (S0 * S0).trace(), det = S0.determinant();
  INFO("tr(S^2) relative change " << ((S1 * S1).trace() - t2) / t2 << ", det(S) relative change "
       << (S1.determinant() - det) / det);
  CHECK(std::abs((S1 * S1).trace() - t2) / t2 < 1e-6);
  CHECK(std::abs(S1.determinant() - det) / std::abs(det) < 1e-6);
  CHECK(std::abs(S1.trace()) < 1e-9 * S0.norm());
  CHECK((S1 - S1.transpose()).norm() < 1e-14 * S0.norm());
}

TEST_CASE("strength: Jaumann elastic rate is 2 mu dev(D) dt from S = 0", "[strength]") {
  const double mu = 80e9, dt = 1e-8;
  {
    // pure shear strain rate (no spin): L = D, traceless
    const double g = 1e3;  // 1/s
    Mat3 L = Mat3::Zero();
    L(0, 1) = L(1, 0) = g;
    const Mat3 S = jaumann_update(Mat3::Zero(), L, mu, dt);
    Mat3 expect = Mat3::Zero();
    expect(0, 1) = expect(1, 0) = 2 * mu * g * dt;
    CHECK((S - expect).norm() < 1e-12 * expect.norm());
  }
  {
    // uniaxial strain rate diag(r, 0, 0): dev(D) = r diag(2/3, -1/3, -1/3)
    const double r = 2e3;
    Mat3 L = Mat3::Zero();
    L(0, 0) = r;
    const Mat3 S = jaumann_update(Mat3::Zero(), L, mu, dt);
    Mat3 expect = Mat3::Zero();
    expect.diagonal() << 2.0 / 3.0, -1.0 / 3.0, -1.0 / 3.0;
    expect *= 2 * mu * r * dt;
    CHECK((S - expect).norm() < 1e-12 * expect.norm());
  }
  {
    // simple shear L = [[0, g], [0, 0]]: D = g/2 (e_xy + e_yx), spin -g/2;
    // one step from S = 0 with the midpoint rule:
    //   Smid = 2 mu D dt/2,  S = 2 mu D dt + dt (W Smid - Smid W)
    const double g = 1e3;
    Mat3 L = Mat3::Zero();
    L(0, 1) = g;
    const Mat3 D = 0.5 * (L + L.transpose()), W = 0.5 * (L - L.transpose());
    const Mat3 Smid = mu * D * dt;
    const Mat3 expect = 2 * mu * D * dt + dt * (W * Smid - Smid * W);
    const Mat3 S = jaumann_update(Mat3::Zero(), L, mu, dt);
    CHECK((S - expect).norm() < 1e-12 * expect.norm());
    // The spin term gives the normal stresses of the classical Jaumann
    // simple-shear solution S_xx = -S_yy = mu (1 - cos gamma) ~ mu gamma^2 / 2,
    // gamma = g dt: positive S_xx (a sign error in the spin terms flips it).
    CHECK(S(0, 0) == Approx(0.5 * mu * g * g * dt * dt).epsilon(1e-9));
    CHECK(S(1, 1) == Approx(-0.5 * mu * g * g * dt * dt).epsilon(1e-9));
  }
}

TEST_CASE("strength: the planar Jaumann update is the general one, bit for bit, on planar tensors", "[strength]") {
  // 1-D and 2-D runs take jaumann_update_planar (constitutive_pass.hpp,
  // plane_stress.hpp): it must be the general update with its exact-zero
  // terms left out, for any in-plane L (with or without a zz rate, as in
  // plane stress) and any planar S, on and after many steps.
  std::uint64_t seed = 12345;
  auto uniform = [&seed]() {  // a fixed LCG: the same draws on every platform
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(seed >> 11) * 0x1.0p-53 * 2.0 - 1.0;
  };
  const double mu = 26e9, dt = 2e-8;
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Mat3 L = Mat3::Zero(), S = Mat3::Zero();
    L(0, 0) = 1e4 * uniform(); L(0, 1) = 1e4 * uniform(); L(1, 0) = 1e4 * uniform(); L(1, 1) = 1e4 * uniform();
    if (trial % 2) L(2, 2) = 1e4 * uniform();
    S(0, 0) = 1e8 * uniform(); S(1, 1) = 1e8 * uniform(); S(2, 2) = -S(0, 0) - S(1, 1);
    S(0, 1) = S(1, 0) = 1e8 * uniform();
    Mat3 Sg = S, Sp = S;
    for (int step = 0; step < 50; ++step) {
      Sg = jaumann_update(Sg, L, mu, dt);
      Sp = jaumann_update_planar(Sp, L, mu, dt);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          INFO("trial " << trial << " step " << step << " entry " << r << c);
          REQUIRE(Sp(r, c) == Sg(r, c));  // == : equal bits, or zeros of either sign
          ++compared;
        }
    }
    CHECK(Sg(0, 0) != S(0, 0));  // the update did change S (a copy would pass the equality)
  }
  CHECK(compared == 200 * 50 * 9);
}

TEST_CASE("strength (engine, 2-D): simple shear gives the Jaumann solution, S_xx = -S_yy = mu (1 - cos gamma)",
          "[strength][engine]") {
  // A free elastic block with v = (g y, 0): in the interior, until the waves
  // from the free surfaces arrive (c_L t < 10 mm here), the flow is
  // homogeneous simple shear, L = [[0, g], [0, 0]], whose hypoelastic
  // Jaumann solution is S_xy = mu sin(gamma), S_xx = -S_yy = mu (1 - cos gamma),
  // gamma = g t. S_xy tests the engine's strain rate; S_xx exists only
  // through the spin terms, with the sign of the spin: it tests the velocity
  // gradient convention L^{ab} = dv^a/dx^b together with the Jaumann update
  // (with L transposed the spin flips and S_xx comes out near -1.1 mu (1 - cos
  // gamma); the rotating-disc test of test_momentum2d.cpp cannot see that).
  // Measured at t = 1.1 us (gamma = 0.033): S_xy / (mu sin gamma) = 1.0105, the
  // 2-D lattice factor of the uncorrected gradient (test_kernel.cpp), and
  // S_xx, S_yy = 0.925, -0.973 times mu (1 - cos gamma); the few % come from
  // the lattice sums as the lattice shears.
  const double g = 3e4, half = 12e-3, dx = 0.5e-3, mu = 80e9, t_end = 1.1e-6;
  SceneSpec s;
  s.dim = 2;
  s.hdx = 1.3;
  s.cfl = 0.3;
  s.t_end = t_end;
  s.viscosity.enabled = false;
  s.materials.push_back(test::elastic("steel", 7850.0, 160e9, mu));
  BodySpec b;
  b.name = "block";
  b.dx = dx;
  b.x = lattice_fill(*make_rectangle(Vec3{-half, -half, 0}, Vec3{half, half, 0}), 2, dx);
  for (const auto& x : b.x) b.v.push_back(Vec3{g * x[1], 0, 0});
  s.bodies = {b};
  auto sim = Simulation::create(s);
  sim->run();
  auto& v = sim->state();
  const auto x = v.values("x"), y = v.values("y"), sxx = v.values("s_xx"), sxy = v.values("s_xy"),
             syy = v.values("s_yy");
  double axx = 0, axy = 0, ayy = 0;
  int n = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::abs(x[i]) < 2e-3 && std::abs(y[i]) < 2e-3) { axx += sxx[i]; axy += sxy[i]; ayy += syy[i]; ++n; }
  REQUIRE(n > 30);
  axx /= n; axy /= n; ayy /= n;
  const double gam = g * v.time();
  const double shear = axy / (mu * std::sin(gam)), nxx = axx / (mu * (1 - std::cos(gam))),
               nyy = ayy / (mu * (1 - std::cos(gam)));
  INFO("t " << v.time() << ", gamma " << gam << ", " << n << " central particles: S_xy / (mu sin gamma) " << shear
       << ", S_xx / (mu (1 - cos gamma)) " << nxx << ", S_yy / (mu (1 - cos gamma)) " << nyy);
  CHECK(v.time() == Approx(t_end));
  CHECK(std::abs(shear - 1) < 0.02);
  CHECK(std::abs(nxx - 1) < 0.15);
  CHECK(std::abs(nyy + 1) < 0.15);
}
