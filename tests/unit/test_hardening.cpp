// Yield models beyond perfect plasticity: linear hardening and Johnson-Cook.
#include <catch2/catch.hpp>

#include "materials/strength.hpp"

using namespace sphlua;

TEST_CASE("linear hardening: the return is consistent with Y = Y0 + H eps_p", "[strength][hardening]") {
  const Real mu = 80e9, Y0 = 0.4e9, H = 0.1e9 * 3;
  Mat3 S = Mat3::Zero();
  S(0, 1) = S(1, 0) = 1.0e9;  // pure shear, von Mises sqrt(3) * 1e9
  const Real q = von_mises(S);
  const Real deps = radial_return(S, mu, Y0, H);
  // consistency: the returned stress sits on the updated yield surface, and
  // the plastic strain is what the elastic predictor over-shot by
  CHECK(von_mises(S) == Approx(Y0 + H * deps).epsilon(1e-12));
  CHECK(q - 3 * mu * deps == Approx(Y0 + H * deps).epsilon(1e-12));
  // perfect plasticity (H = 0) would return to Y0 with a larger increment
  Mat3 S2 = Mat3::Zero();
  S2(0, 1) = S2(1, 0) = 1.0e9;
  const Real deps0 = radial_return(S2, mu, Y0);
  CHECK(deps0 > deps);
  CHECK(von_mises(S2) == Approx(Y0).epsilon(1e-12));
}

TEST_CASE("Johnson-Cook flow stress against hand values", "[strength][johnson-cook]") {
  // OFHC copper (Johnson & Cook 1983): A 90 MPa, B 292 MPa, n 0.31, C 0.025, m 1.09
  const JohnsonCook jc{90e6, 292e6, 0.31, 0.025, 1.0, 1.09, 293.0, 1356.0, 383.0};
  CHECK(jc.yield(0.0, 1.0, 0.0) == Approx(90e6));                   // reference state
  CHECK(jc.yield(0.2, 1.0, 0.0) == Approx(90e6 + 292e6 * std::pow(0.2, 0.31)));
  CHECK(jc.yield(0.0, 1000.0, 0.0) == Approx(90e6 * (1 + 0.025 * std::log(1000.0))));
  // half-way to melting: T* = 0.5, e = cv (T - T_room)
  const Real e = 383.0 * 0.5 * (1356.0 - 293.0);
  CHECK(jc.yield(0.0, 1.0, e) == Approx(90e6 * (1 - std::pow(0.5, 1.09))));
  CHECK(jc.yield(0.0, 1.0, 10 * e) == 0.0);  // melted: no strength
}
