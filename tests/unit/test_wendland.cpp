// Wendland C2: unit integral in 1, 2 and 3-D and a derivative that matches W.
#include <catch2/catch.hpp>

#include "kernels/wendland_c2.hpp"

using namespace sphlua;

namespace {
template <int D>
double lattice_integral(double h, double spacing) {
  const int n = static_cast<int>(2.0 * h / spacing) + 2;
  double sum = 0;
  const int ny = D >= 2 ? n : 0, nz = D >= 3 ? n : 0;
  for (int i = -n; i <= n; ++i)
    for (int j = -ny; j <= ny; ++j)
      for (int k = -nz; k <= nz; ++k) {
        const double r = spacing * std::sqrt(double(i * i + j * j + k * k));
        sum += WendlandC2<D>::W(r, h);
      }
  return sum * std::pow(spacing, D);
}
}  // namespace

TEST_CASE("Wendland C2 integrates to one in 1, 2 and 3-D", "[kernel][wendland]") {
  CHECK(lattice_integral<1>(1.0, 0.01) == Approx(1.0).epsilon(1e-6));
  CHECK(lattice_integral<2>(1.0, 0.02) == Approx(1.0).epsilon(1e-5));
  CHECK(lattice_integral<3>(1.0, 0.05) == Approx(1.0).epsilon(1e-4));
}

TEST_CASE("Wendland C2 derivative matches a finite difference, zero beyond 2h", "[kernel][wendland]") {
  const double h = 0.7, d = 1e-6;
  for (double r : {0.1, 0.5, 0.9, 1.3, 1.9}) {
    const double fd2 = (WendlandC2<2>::W(r + d, h) - WendlandC2<2>::W(r - d, h)) / (2 * d);
    const double fd1 = (WendlandC2<1>::W(r + d, h) - WendlandC2<1>::W(r - d, h)) / (2 * d);
    CHECK(WendlandC2<2>::dWdr(r, h) == Approx(fd2).epsilon(1e-6));
    CHECK(WendlandC2<1>::dWdr(r, h) == Approx(fd1).epsilon(1e-6));
  }
  CHECK(WendlandC2<3>::W(2.0 * h, h) == 0.0);
  CHECK(WendlandC2<3>::dWdr(2.0 * h + 1e-9, h) == 0.0);
}
