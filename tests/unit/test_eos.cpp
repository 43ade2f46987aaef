// Equations of state, docs/formulation.md section 4: values against hand-computed
// references, the tension branch option, and the isentropic dP/drho against a
// finite difference along an isentrope.
#include <catch2/catch.hpp>

#include <cmath>

#include "materials/eos.hpp"
#include "api/scene.hpp"
#include "models/registry.hpp"

using namespace sphlua;

namespace {
// steel-like Mie-Grueneisen parameters
constexpr double kRho0 = 7850.0, kC = 3630.0, kS = 1.8, kGamma = 1.81;

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }
}  // namespace

TEST_CASE("eos: linear P = K (rho/rho0 - 1)", "[eos]") {
  const LinearEos eos{kRho0, 160e9};
  const double rho = 1.01 * kRho0;
  const EosState s = eos(rho, 12345.0);  // e plays no part
  CHECK(rel(s.p, 0.01 * 160e9) < 1e-12);
  // dpdrho is the spec's sound speed squared for a strengthless material,
  // c^2 = K / rho (docs/formulation.md 4), not the derivative K / rho0 of P.
  CHECK(rel(s.dpdrho, 160e9 / rho) < 1e-14);
  CHECK(eos(kRho0, 0.0).p == 0.0);
  CHECK(rel(eos(0.98 * kRho0, 0.0).p, -0.02 * 160e9) < 1e-12);
}

TEST_CASE("eos: Mie-Grueneisen in compression against a hand computation", "[eos]") {
  const MieGrueneisenEos eos{kRho0, kC, kS, kGamma};
  // a0 = rho0 C^2 = 7850 * 3630^2                       = 1.03438665e11
  // b0 = a0 (1 + 2 (S - 1)) = a0 * 2.6                   = 2.68940529e11
  // c0 = a0 (2 (S - 1) + 3 (S - 1)^2) = a0 (1.6 + 1.92)  = a0 * 3.52 = 3.641041008e11
  const double a0 = 1.03438665e11, b0 = 2.68940529e11, c0 = 3.641041008e11;
  CHECK(rel(eos.a0(), a0) < 1e-14);
  CHECK(rel(eos.b0(), b0) < 1e-14);
  CHECK(rel(eos.c0(), c0) < 1e-14);
  // eta = 0.1: rho = 1.1 * 7850 = 8635, e = 1e5 J/kg
  // P_H = a0 0.1 + b0 0.01 + c0 0.001
  //     = 1.03438665e10 + 2.68940529e9 + 3.641041008e8  = 1.33973758908e10
  // P   = (1 - 1.81 * 0.1 / 2) P_H + 1.81 * 8635 * 1e5
  //     = 0.9095 * 1.33973758908e10 + 1.562935e9
  //     = 1.21849133726826e10 + 1.562935e9               = 1.37478483726826e10
  const double pH = 1.0343866500e10 + 2.68940529e9 + 3.641041008e8;
  CHECK(rel(pH, 1.33973758908e10) < 1e-14);
  const double p_ref = 0.9095 * 1.33973758908e10 + 1.562935e9;
  CHECK(rel(p_ref, 1.37478483726826e10) < 1e-14);
  const EosState s = eos(1.1 * kRho0, 1e5);
  CHECK(rel(s.p, p_ref) < 1e-12);
  // e enters only through Gamma rho e
  CHECK(rel(eos(1.1 * kRho0, 0.0).p, 0.9095 * 1.33973758908e10) < 1e-12);
  CHECK(eos(kRho0, 0.0).p == 0.0);
}

TEST_CASE("eos: Mie-Grueneisen tension branch, linear by default, cubic as an option", "[eos]") {
  // eta = -0.05: rho = 0.95 * 7850 = 7457.5, e = 1e5
  // linear: P_H = a0 eta = -5.171933250e9
  //         P = (1 + 1.81 * 0.05 / 2) P_H + 1.81 * 7457.5 * 1e5
  //           = 1.04525 * (-5.17193325e9) + 1.3498075e9 = -4.0561557295625e9
  // cubic:  P_H = a0 eta^3 = -1.2929833125e7
  //         P = 1.04525 * (-1.2929833125e7) + 1.3498075e9 = 1.3362925919260938e9
  const double rho = 0.95 * kRho0, e = 1e5;
  const MieGrueneisenEos lin{kRho0, kC, kS, kGamma};
  CHECK_FALSE(lin.cubic_tension);
  CHECK(rel(lin(rho, e).p, 1.04525 * -5.17193325e9 + 1.3498075e9) < 1e-12);
  CHECK(rel(lin(rho, e).p, -4.0561557295625e9) < 1e-12);
  const MieGrueneisenEos cub{kRho0, kC, kS, kGamma, true};
  CHECK(rel(cub(rho, e).p, 1.04525 * -1.2929833125e7 + 1.3498075e9) < 1e-12);
  CHECK(rel(cub(rho, e).p, 1.3362925919260938e9) < 1e-12);

  // the scene option reaches the EOS
  MaterialSpec m;
  m.rho0 = kRho0;
  m.eos = EosSpec::of("mie-grueneisen", {{"C", kC}, {"S", kS}, {"Gamma", kGamma}});
  const EosModel& mg = *find_eos("mie-grueneisen");
  check_params(mg.params, m.eos.params, "test");  // fills tension = linear
  CHECK(rel(mg.value(m.eos.params, m.rho0, rho, e).p, -4.0561557295625e9) < 1e-12);
  m.eos.params.words["tension"] = "cubic";
  CHECK(rel(mg.value(m.eos.params, m.rho0, rho, e).p, 1.3362925919260938e9) < 1e-12);
}

TEST_CASE("eos: Mie-Grueneisen dP/drho is the isentropic derivative (de = P/rho^2 drho)", "[eos]") {
  const MieGrueneisenEos eos{kRho0, kC, kS, kGamma};
  for (double eta : {0.005, 0.02, 0.1, 0.25}) {
    for (double e : {0.0, 1e5, 2e6}) {
      const double rho = (1 + eta) * kRho0;
      const EosState s = eos(rho, e);
      // Central difference along the isentrope through (rho, e): to first
      // order e(rho +- d) = e +- (P / rho^2) d; the second-order terms are the
      // same on both sides and cancel in the difference, so it is O(d^2).
      const double d = 1e-5 * rho;
      const double de = s.p / (rho * rho) * d;
      const double fd = (eos(rho + d, e + de).p - eos(rho - d, e - de).p) / (2 * d);
      INFO("eta " << eta << ", e " << e << ": dpdrho " << s.dpdrho << ", isentropic FD " << fd
           << ", at constant e " << (eos(rho + d, e).p - eos(rho - d, e).p) / (2 * d));
      CHECK(rel(s.dpdrho, fd) < 1e-5);
    }
  }
}
