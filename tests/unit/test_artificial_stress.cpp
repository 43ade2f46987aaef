// Artificial stress: R follows the tensile principal stresses, and the term
// changes the motion only where the material is in tension.
#include <catch2/catch.hpp>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"
#include "physics/artificial_stress.hpp"

using namespace sphlua;

TEST_CASE("artificial stress tensor: -eps sigma/rho^2 on tensile principal axes only", "[artificial-stress]") {
  Dim<2>::Mat s;
  s << 1000, 500, 500, 1000;  // principal 1500 (along (1,1)) and 500
  const auto r = artificial_stress_tensor<2>(s, 10.0, 0.3);
  CHECK(r(0, 0) == Approx(-0.3 * 1000 / 100));
  CHECK(r(0, 1) == Approx(-0.3 * 500 / 100));
  Dim<2>::Mat c;
  c << -1000, 0, 0, 300;  // compression along x is ignored
  const auto rc = artificial_stress_tensor<2>(c, 10.0, 0.3);
  CHECK(rc(0, 0) == 0.0);
  CHECK(rc(1, 1) == Approx(-0.3 * 300 / 100));
}

TEST_CASE("artificial stress in a run: R from the current stress, in every scene layout", "[artificial-stress]") {
  // A block stretched along x (v_x = k x): every particle's R_xx must be
  // -eps sigma_xx / rho^2, with one body or with a second body present (a
  // multi-body pipeline once silently computed R from a dead temporary).
  for (int bodies = 1; bodies <= 2; ++bodies) {
    SceneSpec s;
    s.dim = 2;
    s.dt = 1e-7;
    s.max_steps = 50;
    s.viscosity.enabled = false;
    s.artificial_stress.enabled = true;
    s.contact = ContactMode::Continuum;
    MaterialSpec m;
    m.name = "rubber";
    m.rho0 = 1000;
    m.eos.params.numbers["K"] = 3.25e6;
    m.strength = StrengthSpec::of("elastic", {{"mu", 7.2e5}});
    s.materials.push_back(m);
    BodySpec b;
    b.name = "block";
    b.dx = 2e-3;
    b.x = lattice_fill(*make_rectangle({-0.02, -0.02, 0}, {0.02, 0.02, 0}), 2, b.dx);
    for (const auto& x : b.x) b.v.push_back({100 * x[0], 0, 0});
    s.bodies.push_back(b);
    if (bodies == 2) {
      BodySpec c = b;
      c.name = "other";
      c.x = lattice_fill(*make_rectangle({-0.02, 0.03, 0}, {0.02, 0.04, 0}), 2, b.dx);
      c.v.assign(c.x.size(), {0, 0, 0});
      s.bodies.push_back(c);
    }
    auto sim = Simulation::create(s);
    sim->advance(50);
    auto& st = sim->state();
    const auto rxx = st.values("r_xx", {0, 0, -1}), sxx = st.values("sigma_xx", {0, 0, -1}),
               syy = st.values("sigma_yy", {0, 0, -1}), sxy = st.values("sigma_xy", {0, 0, -1}),
               rho = st.values("rho", {0, 0, -1});
    long tensile = 0;
    for (std::size_t i = 0; i < rxx.size(); ++i) {
      Dim<2>::Mat sig;
      sig << sxx[i], sxy[i], sxy[i], syy[i];
      const auto ref = artificial_stress_tensor<2>(sig, rho[i], 0.3);
      CHECK(rxx[i] == Approx(ref(0, 0)).margin(1e-15));
      if (ref(0, 0) < 0) ++tensile;
    }
    INFO("bodies " << bodies);
    CHECK(tensile > static_cast<long>(rxx.size()) / 2);
  }
}
