// Initial state from (rho, e, p, T): every inversion checked by the EOS
// itself (the derived state gives back the pressure asked for), the refused
// combinations, and the engine taking per-particle rho and e (mass = rho x
// site volume) while a scene without them is unchanged.
#include <catch2/catch.hpp>

#include <cmath>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"
#include "materials/initial_state.hpp"
#include "models/registry.hpp"

using namespace sphlua;

namespace {

enum class Kind { IdealGas, Linear, Tait, MieGruneisen };

MaterialSpec material(Kind kind, double Gamma = 2.0) {
  MaterialSpec m;
  m.name = "m";
  switch (kind) {
    case Kind::IdealGas: m.rho0 = 1.2; m.eos = EosSpec::of("ideal-gas", {{"gamma", 1.4}}); break;
    case Kind::Linear: m.rho0 = 2700; m.eos = EosSpec::of("linear", {{"K", 70e9}}); break;
    case Kind::Tait: m.rho0 = 1000; m.eos = EosSpec::of("tait", {{"c0", 1480}, {"gamma", 7}}); break;
    case Kind::MieGruneisen:
      m.rho0 = 8930;
      m.eos = EosSpec::of("mie-grueneisen", {{"C", 3940}, {"S", 1.49}, {"Gamma", Gamma}});
      break;
  }
  check_params(find_eos(m.eos.kind)->params, m.eos.params, "eos");  // the defaults filled in
  return m;
}

double pressure(const MaterialSpec& m, const InitialState& s) {
  return find_eos(m.eos.kind)->value(m.eos.params, m.rho0, s.rho, s.e).p;
}

StateKeys keys(bool rho, bool e, bool p, bool T) {
  StateKeys k;
  k.rho = rho, k.e = e, k.p = p, k.T = T;
  return k;
}

}  // namespace

TEST_CASE("p given: the derived state gives the pressure back through the EOS", "[initial_state]") {
  struct Case {
    Kind kind;
    bool rho;
    double rho_value, p;
  };
  for (const Case c : {Case{Kind::IdealGas, true, 0.125, 0.1}, Case{Kind::IdealGas, false, 0, 1e5},
                       Case{Kind::MieGruneisen, true, 9200, 3e10}, Case{Kind::MieGruneisen, false, 0, 2e9},
                       Case{Kind::MieGruneisen, true, 8000, -1e9}, Case{Kind::Linear, false, 0, -3e9},
                       Case{Kind::Tait, false, 0, 5e7}, Case{Kind::Tait, false, 0, -1e5}}) {
    const MaterialSpec m = material(c.kind);
    INFO(static_cast<int>(c.kind) << " p = " << c.p);
    StateValues v;
    v.rho = c.rho_value;
    v.p = c.p;
    const auto k = keys(c.rho, false, true, false);
    check_state_keys(m, k);
    const InitialState s = resolve_state(m, k, v);
    CHECK(pressure(m, s) == Approx(c.p).epsilon(1e-12).margin(1e-6));
    CHECK(s.e >= 0);
    if (c.rho) CHECK(s.rho == c.rho_value);
    if (c.kind == Kind::Linear || c.kind == Kind::Tait) CHECK(s.e == 0);  // p sets rho, not e
  }
}

TEST_CASE("e and T given; defaults", "[initial_state]") {
  MaterialSpec jc = material(Kind::MieGruneisen);
  jc.strength = StrengthSpec::of("johnson-cook", {{"mu", 46e9}, {"A", 90e6}, {"B", 292e6}, {"n", 0.31}, {"cv", 383},
                                                   {"T_room", 293}, {"T_melt", 1356}});
  StateValues v;
  v.T = 500;
  const InitialState t = resolve_state(jc, keys(false, false, false, true), v);
  CHECK(t.e == Approx(383.0 * 207.0).epsilon(1e-15));
  CHECK(t.rho == jc.rho0);
  v = {};
  v.e = 3.0;
  const InitialState e = resolve_state(material(Kind::IdealGas), keys(false, true, false, false), v);
  CHECK(e.e == 3.0);
  CHECK(e.rho == 1.2);
}

TEST_CASE("contradictory or impossible states are refused, naming the key", "[initial_state]") {
  auto refused_keys = [](const MaterialSpec& m, StateKeys k, const char* key, const char* text) {
    try {
      check_state_keys(m, k);
      FAIL("accepted");
    } catch (const InitialStateError& e) {
      CHECK(e.key == key);
      CHECK_THAT(e.what(), Catch::Contains(text));
    }
  };
  refused_keys(material(Kind::IdealGas), keys(false, true, true, false), "p", "not e and p");
  refused_keys(material(Kind::IdealGas), keys(false, false, false, true), "T", "defines a temperature");
  refused_keys(material(Kind::Tait), keys(true, false, true, false), "p", "p sets rho");
  refused_keys(material(Kind::MieGruneisen, 0.0), keys(false, false, true, false), "p",
               "the pressure does not depend on e (C 3940, S 1.49, Gamma 0");

  auto refused = [](const MaterialSpec& m, StateKeys k, StateValues v, const char* key, const char* text) {
    try {
      resolve_state(m, k, v);
      FAIL("accepted");
    } catch (const InitialStateError& e) {
      CHECK(e.key == key);
      CHECK_THAT(e.what(), Catch::Contains(text));
    }
  };
  StateValues v;
  v.rho = 0;
  refused(material(Kind::IdealGas), keys(true, false, false, false), v, "rho", "rho must be > 0");
  v = {};
  v.e = -1;
  refused(material(Kind::IdealGas), keys(false, true, false, false), v, "e", "e must be >= 0");
  v = {};
  v.rho = 6000;
  refused(material(Kind::Linear), keys(true, false, false, false), v, "rho", "more than a factor 2");
  v = {};
  v.rho = 9500;
  v.p = 1e8;
  refused(material(Kind::MieGruneisen), keys(true, false, true, false), v, "p", "below the cold pressure");
  v = {};
  v.p = -4e8;  // B = rho0 c0^2 / gamma = 3.13e8
  refused(material(Kind::Tait), keys(false, false, true, false), v, "p", "below what the Tait EOS reaches at any density > 0");
}

TEST_CASE("the engine takes per-particle rho and e and the site volume; without them nothing changes",
          "[initial_state][lattice]") {
  SceneSpec s;
  s.dim = 1;
  s.hdx = 1.3;
  s.max_steps = 1;
  s.contact = ContactMode::Continuum;
  s.materials.push_back(material(Kind::IdealGas));
  BodySpec b;
  b.name = "gas";
  b.dx = 0.01;
  b.x = lattice_fill(*make_segment(0, 1), 1, b.dx);
  b.v.assign(b.x.size(), Vec3{0, 0, 0});
  BodySpec plain = b;  // no state: rho0 and e = 0
  for (const auto& x : b.x) {
    b.rho.push_back(1 + x[0]);
    b.e.push_back(2 + x[0]);
  }
  b.site_volume = 0.02;
  b.h_spacing = 0.015;
  s.bodies = {b};
  auto sim = Simulation::create(s);
  StepView& v = sim->state();
  const auto rho = v.values("rho"), e = v.values("e"), m = v.values("m"), h = v.values("h");
  REQUIRE(rho.size() == b.x.size());
  for (std::size_t i = 0; i < rho.size(); ++i) {
    CHECK(rho[i] == b.rho[i]);
    CHECK(e[i] == b.e[i]);
    CHECK(m[i] == b.rho[i] * 0.02);
    CHECK(h[i] == 1.3 * 0.015);
  }
  s.bodies = {plain};
  auto sim0 = Simulation::create(s);
  const auto m0 = sim0->state().values("m"), e0 = sim0->state().values("e"), h0 = sim0->state().values("h");
  for (std::size_t i = 0; i < m0.size(); ++i) {
    CHECK(m0[i] == 1.2 * 0.01);
    CHECK(e0[i] == 0.0);
    CHECK(h0[i] == 1.3 * 0.01);
  }
  // A wrong length or value is refused by the scene check, naming the option.
  BodySpec bad = b;
  bad.e.pop_back();
  s.bodies = {bad};
  CHECK_THROWS_WITH(Simulation::create(s), Catch::Contains("one initial internal energy per particle"));
  bad = b;
  bad.rho[3] = -1;
  s.bodies = {bad};
  CHECK_THROWS_WITH(Simulation::create(s), Catch::Contains("the initial density must be > 0"));
}
