// EOS for fluid-like scenes: Tait / stiffened gas and the ideal gas.
#include <catch2/catch.hpp>

#include "materials/eos.hpp"

using namespace sphlua;

TEST_CASE("Tait: gamma 7 by hand, gamma 1 is P = c0^2 (rho - rho0)", "[eos][tait]") {
  const TaitEos water{1000.0, 50.0, 7.0};
  const Real B = 1000.0 * 2500.0 / 7.0;
  CHECK(water(1010.0, 0).p == Approx(B * (std::pow(1.01, 7.0) - 1.0)).epsilon(1e-14));
  const Real h = 1e-4;
  const Real fd = (water(1010.0 + h, 0).p - water(1010.0 - h, 0).p) / (2 * h);
  CHECK(water(1010.0, 0).dpdrho == Approx(fd).epsilon(1e-7));
  const TaitEos iso{1000.0, 50.0, 1.0};
  CHECK(iso(1003.0, 0).p == Approx(2500.0 * 3.0).epsilon(1e-12));  // 1003/1000 - 1 rounds
  CHECK(iso(1003.0, 0).dpdrho == Approx(2500.0).epsilon(1e-14));
}

TEST_CASE("ideal gas: P = (gamma - 1) rho e, c^2 = gamma P / rho", "[eos][ideal-gas]") {
  const IdealGasEos air{1.4};
  const auto s = air(1.2, 2.5e5);
  CHECK(s.p == Approx(0.4 * 1.2 * 2.5e5).epsilon(1e-14));
  CHECK(s.dpdrho == Approx(1.4 * s.p / 1.2).epsilon(1e-14));
  // isentropic check: along de = P / rho^2 drho, dP/drho equals c^2
  const Real rho = 1.2, e = 2.5e5, d = 1e-6;
  const Real p_plus = air(rho + d, e + s.p / (rho * rho) * d).p;
  const Real p_minus = air(rho - d, e - s.p / (rho * rho) * d).p;
  CHECK((p_plus - p_minus) / (2 * d) == Approx(s.dpdrho).epsilon(1e-6));
}
