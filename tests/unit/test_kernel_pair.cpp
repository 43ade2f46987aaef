// The pair loops' kernel evaluation W_F_r2(r^2, 1/h) (kernels/*.hpp) takes
// no square root or division beyond the support and no division where its
// gradient is a polynomial: it must still be W(r, h) and dWdr(r, h)/r, the
// reference forms, to round-off, over the whole support and in 1, 2 and 3-D,
// and exactly zero beyond (the Verlet skin's candidates).
// Measured: at most 9e-16 of |ref| + the kernel's scale (W(0), W(0)/h^2).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <vector>

#include "kernels/cubic_spline.hpp"
#include "kernels/kernel_batch.hpp"
#include "kernels/wendland_c2.hpp"

using namespace sphlua;

namespace {

// Largest relative difference of W and F over q in (0, 2) (dense, and both
// sides of the branch point q = 1), against the reference forms, and checks
// the zeros beyond the support.
template <class K>
void check_kernel(double h) {
  const double ih = 1.0 / h;
  const double w0 = K::W(0.0, h), f0 = w0 / (h * h);
  double worst_w = 0, worst_f = 0;
  auto at = [&](double q) {
    const double r = q * h;
    double W, F;
    K::W_F_r2(r * r, ih, W, F);
    const double Wref = K::W(r, h), Fref = K::dWdr(r, h) / r;
    // relative, plus the kernel's scale: near q = 2 both go to zero as
    // (2 - q)^3 and (2 - q)^2, and 2 - q takes the rounding of q (r/h in
    // the reference, r ih here) with a large relative weight
    worst_w = std::max(worst_w, std::abs(W - Wref) / (std::abs(Wref) + w0));
    worst_f = std::max(worst_f, std::abs(F - Fref) / (std::abs(Fref) + f0));
  };
  for (int k = 1; k < 20000; ++k) at(2.0 * k / 20000.0);
  for (double q : {1e-9, 0.999999999999, 1.0, 1.000000000001, 1.999999}) at(q);
  INFO("max relative difference: W " << worst_w << ", F " << worst_f);
  CHECK(worst_w < 1e-14);
  CHECK(worst_f < 1e-14);
  // beyond the support: exactly zero, and at the support's edge
  for (double q : {2.0, 2.0000001, 2.2, 2.4, 10.0}) {
    double W = 1, F = 1;
    K::W_F_r2((q * h) * (q * h), ih, W, F);
    CHECK(W == 0.0);
    CHECK(F == 0.0);
  }
  // at r = 0: W the peak, F = 0 (as the pair lists have always taken it)
  double W, F;
  K::W_F_r2(0.0, ih, W, F);
  CHECK(W == Approx(w0).epsilon(1e-15));
  CHECK(F == 0.0);
  // the (r, h) form is the same evaluation
  double W2, F2;
  K::W_F(0.7 * h, h, W2, F2);
  K::W_F_r2((0.7 * h) * (0.7 * h), ih, W, F);
  CHECK(W2 == W);
  CHECK(F2 == F);
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("kernel: W_F_r2 equals W and dWdr/r to round-off, zero beyond the support", "[kernel]",
                       ((int D), D), 1, 2, 3) {
  for (double h : {1.3e-3, 0.7, 2.6e-4}) {
    INFO("h = " << h);
    check_kernel<CubicSpline<D>>(h);
    check_kernel<WendlandC2<D>>(h);
  }
}

// The batched evaluation of the pair filter (kernels/kernel_batch.hpp: a
// branch-free, vectorised cubic spline; the plain loop for Wendland) must be
// bitwise W_F_r2, element by element: over the support, both sides of q = 1
// and q = 2, r = 0, beyond the support, and a second smoothing length (pairs
// of unequal h take 1/h_ij from the pair). Batches of odd lengths exercise
// the vector loop's scalar remainder.
namespace {

template <class K>
void check_batch() {
  std::vector<double> r2, ih;
  for (double h : {1.3e-4, 2.7e-3}) {
    for (int k = 0; k <= 4001; ++k) {
      const double q = 2.4 * k / 4001.0;
      r2.push_back((q * h) * (q * h));
      ih.push_back(1.0 / h);
    }
    for (double q : {0.0, 1e-9, 0.999999999999, 1.0, 1.000000000001, 1.999999999999, 2.0, 2.000000000001}) {
      r2.push_back((q * h) * (q * h));
      ih.push_back(1.0 / h);
    }
  }
  for (std::size_t n : {r2.size(), std::size_t{1}, std::size_t{3}, std::size_t{7}}) {
    std::vector<double> W(r2.begin(), r2.begin() + static_cast<long>(n)), F(ih.begin(), ih.begin() + static_cast<long>(n));
    W_F_r2_batch<K>(W.data(), F.data(), n);
    std::size_t differ = 0;
    for (std::size_t k = 0; k < n; ++k) {
      double Wk, Fk;
      K::W_F_r2(r2[k], ih[k], Wk, Fk);
      if (std::memcmp(&Wk, &W[k], sizeof(double)) != 0 || std::memcmp(&Fk, &F[k], sizeof(double)) != 0) ++differ;
    }
    INFO(K::name << ", batch of " << n);
    CHECK(differ == 0);
  }
}

}  // namespace

TEST_CASE("kernel batch: the pair filter's vectorised kernel is bitwise W_F_r2", "[kernel]") {
  check_batch<CubicSpline<1>>();
  check_batch<CubicSpline<2>>();
  check_batch<CubicSpline<3>>();
  check_batch<WendlandC2<2>>();
  check_batch<WendlandC2<3>>();
}
