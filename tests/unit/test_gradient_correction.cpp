// The kernel-gradient correction (physics/gradient_correction_pass.hpp):
// on a lattice block with free surfaces, a linear velocity field v = A x has
// the gradient A everywhere. The corrected SPH gradient reproduces it to
// round-off at every particle, faces, edges and corners included; the plain
// one is off by tens of percent at the surface (the truncated kernel).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "kernels/cubic_spline.hpp"
#include "neighbors/pair_list.hpp"
#include "physics/gradient_correction_pass.hpp"
#include "pipeline/pass_factories.hpp"
#include "test_support.hpp"

using namespace sphlua;

namespace {

template <int D>
struct Block {
  using Vec = typename Dim<D>::Vec;
  using Mat = typename Dim<D>::Mat;
  Particles<D> P;
  PairList<D> pairs;
  PairStore<D> store;  // the dimension's policy (1-D, 2-D store: neighbors/pair_store.hpp)
  std::vector<unsigned char> active, closed;
  std::vector<Vec> bf, bpf;
  std::vector<Mat> sw;
  std::unique_ptr<StepContext<D>> ctx;

  // n^D particles at spacing dx, h = 1.3 dx, v = A x; jitter moves them
  // off the lattice by up to that fraction of dx (a disordered set).
  Block(int n, const Mat& A, Real jitter = 0.0) {
    const Real dx = 0.1, rho = 1000.0;
    int total = 1;
    for (int d = 0; d < D; ++d) total *= n;
    FieldSet fs;
    fs.strength = true;
    P.allocate(total, fs);
    for (int k = 0; k < total; ++k) {
      int r = k;
      for (int d = 0; d < D; ++d) {
        P.x[k][d] = dx * (r % n) + jitter * dx * std::sin(12.9898 * k + 78.233 * d);
        r /= n;
      }
      P.v[k] = A * P.x[k];
      P.m[k] = rho * std::pow(dx, D);
      P.rho[k] = rho;
      P.h[k] = 1.3 * dx;
    }
    pairs.template build<CubicSpline<D>>(P.x, P.h, P.owned);
    ctx = std::make_unique<StepContext<D>>(StepContext<D>{P, pairs, active, bf, bpf, closed, sw, 0.0});
    ctx->store = &store;
  }
  // worst relative error |L_i - A| / |A| over the particles
  Real worst(const Mat& A) const {
    Real e = 0;
    for (std::size_t i = 0; i < P.owned; ++i) e = std::max(e, (P.L[i] - A).norm() / A.norm());
    return e;
  }
};

template <int D>
typename Dim<D>::Mat some_gradient() {
  typename Dim<D>::Mat A;
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) A(a, b) = 1.0 + a - 2.0 * b + 0.5 * a * b;  // not symmetric: strain and spin
  return A;
}

// The velocity gradient L of the engine's continuity pass (the library's
// variant for strength, so this file compiles no pair loop of its own).
template <int D>
std::unique_ptr<Pass<D>> continuity_with_gradient() {
  return make_continuity_pass<D>(PairFlags{.strength = true}, PairPassOptions{}, nullptr);
}

template <int D>
void check_linear_field(int n, Real jitter) {
  const typename Dim<D>::Mat A = some_gradient<D>();
  Block<D> plain(n, A, jitter), corrected(n, A, jitter);
  const auto continuity = continuity_with_gradient<D>();
  GradientCorrectionPass<D> correction;
  continuity->run(*plain.ctx);
  continuity->run(*corrected.ctx);
  correction.run(*corrected.ctx);
  INFO("D = " << D << ", " << plain.P.owned << " particles, jitter " << jitter);
  CHECK(correction.fallbacks() == 0);
  CHECK(corrected.worst(A) < 1e-12);
  CHECK(plain.worst(A) > 0.3);
  // the interior of the plain one is close: it is the surface that is wrong
  std::size_t mid = 0, stride = 1;
  for (int d = 0; d < D; ++d, stride *= n) mid += (n / 2) * stride;  // the centre particle
  CHECK((plain.P.L[mid] - A).norm() / A.norm() < 0.05 + 2 * jitter);
}

}  // namespace

TEST_CASE("gradient correction: a linear velocity field is differentiated exactly, surface included",
          "[gradient-correction]") {
  check_linear_field<1>(12, 0.0);
  check_linear_field<2>(10, 0.0);
  check_linear_field<2>(10, 0.1);
  check_linear_field<3>(7, 0.0);
}

TEST_CASE("gradient correction: a nearly singular B keeps the plain gradient", "[gradient-correction]") {
  // Two particles in 2-D: B has rank one, the correction must not invert it.
  using Mat = Dim<2>::Mat;
  const Mat A = some_gradient<2>();
  Block<2> two(2, A);
  two.P.allocate(2, two.P.fields);
  two.P.x[0] = {0.0, 0.0};
  two.P.x[1] = {0.1, 0.0};
  for (int k = 0; k < 2; ++k) {
    two.P.v[k] = A * two.P.x[k];
    two.P.m[k] = 10.0;
    two.P.rho[k] = 1000.0;
    two.P.h[k] = 0.13;
  }
  two.pairs.build<CubicSpline<2>>(two.P.x, two.P.h, two.P.owned);
  const auto continuity = continuity_with_gradient<2>();
  GradientCorrectionPass<2> correction;
  continuity->run(*two.ctx);
  const Mat before = two.P.L[0];
  correction.run(*two.ctx);
  CHECK(correction.fallbacks() == 2);
  CHECK(two.P.L[0] == before);
  CHECK(std::isfinite(two.P.L[0].norm()));
}

TEST_CASE("gradient correction: momentum stays conserved, the stress changes at the surface", "[gradient-correction]") {
  // The straining block (free surfaces all round) with and without the
  // correction: the momentum equation keeps its symmetric form, so total
  // momentum is conserved to round-off either way; the deviatoric stress of
  // the surface particles is what the correction changes.
  auto run = [](bool corrected) {
    SceneSpec s = test::straining_block(test::steel(1e30, "elastic"), 50);
    s.gradient_correction = corrected;
    // no symmetry that would keep the momentum zero by itself
    for (std::size_t i = 0; i < s.bodies[0].x.size(); ++i) {
      const double x = s.bodies[0].x[i][0], y = s.bodies[0].x[i][1];
      s.bodies[0].v[i] = {-100.0 * x + 5000.0 * (y + 0.01) * (y + 0.01), 5000.0 * x * (y + 0.02), 0};
    }
    auto sim = Simulation::create(s);
    const Vec3 p0 = sim->state().momentum();
    sim->run();
    const Vec3 p1 = sim->state().momentum();
    const double scale = 7850 * 0.04 * 0.04 * 2.0;  // M x the typical speed
    return std::make_pair(std::hypot(p1[0] - p0[0], p1[1] - p0[1]) / scale, sim->state().values("s_xx"));
  };
  const auto [dp_plain, sxx_plain] = run(false);
  const auto [dp_corr, sxx_corr] = run(true);
  INFO("momentum change / (M v): plain " << dp_plain << ", corrected " << dp_corr);
  CHECK(dp_plain < 1e-13);
  CHECK(dp_corr < 1e-13);
  double most = 0;
  for (std::size_t i = 0; i < sxx_plain.size(); ++i)
    most = std::max(most, std::abs(sxx_corr[i] - sxx_plain[i]) / std::abs(sxx_plain[i]));
  CHECK(most > 0.2);
}
