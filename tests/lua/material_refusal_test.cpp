// A material that cannot work (no real sound speed at rho0, no strength) is
// refused before the run, at the sph.material line, naming the option.
#include <catch2/catch.hpp>

#include "support.hpp"

using Catch::Matchers::Contains;

namespace {

// A deck whose line 2 declares the material `spec` and whose run is a dry run.
test::DeckOutcome with_material(const std::string& spec) {
  const std::string deck = "local sim = sph.simulation{ dim = 1, max_steps = 2 }\n"
                           "local m = sph.material{ name = 'bad', rho0 = 2700, " + spec + " }\n"
                           "sim:body{ name = 'bar', material = m, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.001 }\n"
                           "sim:run()\n";
  test::DeckOptions o;
  o.dry_run = true;
  return test::run_text("material.lua", deck, o);
}

void refused(const std::string& spec, const std::string& message) {
  INFO(spec);
  const auto r = with_material(spec);
  CHECK_FALSE(r.ok);
  CHECK(r.kind == sphlua::lua::ErrorKind::Option);
  CHECK_THAT(r.message, Contains("material.lua:2: sph.material: " + message));
}

}  // namespace

TEST_CASE("materials without a real sound speed or strength are refused at their line", "[material][stability]") {
  CHECK(with_material("eos = { kind = 'mie-grueneisen', C = 5240, S = 1.4, Gamma = 1.97 }").ok);
  refused("eos = { kind = 'mie-grueneisen', C = 0, S = 1.4, Gamma = 1.97 }", "option 'eos.C' must be > 0, got 0");
  refused("eos = { kind = 'mie-grueneisen', C = -5240, S = 1.4, Gamma = 1.97 }", "option 'eos.C' must be > 0, got -5240");
  refused("eos = { kind = 'tait', c0 = 0, gamma = 7 }", "option 'eos.c0' must be > 0, got 0");
  refused("eos = { kind = 'linear', K = -70e9 }", "option 'eos.K' must be > 0, got -70000000000");
  refused("eos = { kind = 'ideal-gas', gamma = 1 }", "option 'eos.gamma' must be > 1, got 1");
  refused("eos = { kind = 'linear', K = 70e9 }, strength = { kind = 'elastic', mu = -26e9 }",
          "option 'strength.mu' must be > 0, got -26000000000");
  refused("eos = { kind = 'linear', K = 70e9 }, strength = { kind = 'von-mises', mu = 26e9, yield = 0 }",
          "option 'strength.yield' must be > 0, got 0");
  refused("eos = { kind = 'linear', K = 70e9 }, strength = { kind = 'elastic', mu = 0/0 }",
          "option 'strength.mu' must be a finite number, got ");
  // Each parameter in range, but C^2 overflows: only the engine's check sees it.
  const auto r = with_material("eos = { kind = 'mie-grueneisen', C = 1e200, S = 1.4, Gamma = 1.97 }");
  CHECK_FALSE(r.ok);
  CHECK(r.kind == sphlua::lua::ErrorKind::Option);
  CHECK_THAT(r.message, Contains("material.lua:2: option 'eos.C': material 'bad': the EOS gives no finite, "
                                 "positive sound speed at rho0 (c^2 is not a finite number)"));
}
