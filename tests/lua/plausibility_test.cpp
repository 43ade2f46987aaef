// Values that are valid but look like a unit slip (mu = 80 meant in GPa,
// rho0 = 7.85 in g/cm^3): a warning naming the deck line, the value, its
// units and the unit likely meant, on stderr and in summary.json; the run
// goes on. The bands are the model registry's (models/parameters.hpp).
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>

#include "models/registry.hpp"
#include "support.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// A steel bar (1-D) with these strength options, run for two steps.
std::string bar(const std::string& rho0, const std::string& eos, const std::string& strength) {
  return "local p = sph.params{ steps = 2 }\n"
         "local steel = sph.material{ name = \"steel\", rho0 = " + rho0 + ",\n"
         "  eos = " + eos + ", strength = " + strength + " }\n"
         "local sim = sph.simulation{ dim = 1, max_steps = p.steps }\n"
         "sim:body{ name = \"bar\", material = steel, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.001 }\n"
         "sim:run()\n";
}
const char* const linear = "{ kind = 'linear', K = 160e9 }";
const char* const von_mises = "{ kind = 'von-mises', mu = 80e9, yield = 1e9 }";

std::vector<std::string> warnings_of(const std::string& name, const std::string& deck) {
  const auto o = test::run_text(name, deck);
  INFO(o.message);
  REQUIRE(o.ok);  // warned, not refused: the run went on
  REQUIRE(o.record.stats.has_value());
  CHECK(o.record.stats->steps == 2);
  return o.record.warnings;
}

std::string only(const std::vector<std::string>& w) {
  REQUIRE(w.size() == 1);
  return w.front();
}

}  // namespace

TEST_CASE("a shear modulus in GPa given as Pa is warned, naming the line, value, units and unit meant", "[plausible]") {
  const auto w = warnings_of("mu80.lua", bar("7850", linear, "{ kind = 'von-mises', mu = 80, yield = 1e9 }"));
  CHECK_THAT(only(w), Contains(
        "/mu80.lua:2: warning: sph.material 'steel': mu = 80 Pa is below any solid's shear modulus (1e5 Pa to 1e13 Pa); "
        "is it in GPa? (the deck's units are SI)"));
}

TEST_CASE("a density in g/cm^3 is warned through the shear wave speed it gives", "[plausible]") {
  // 7.85 is a valid density (an aerogel's is lower), but with steel's shear
  // modulus it makes shear waves 100 km/s fast, eight times diamond's.
  const auto w = warnings_of("rho785.lua", bar("7.85", linear, von_mises));
  CHECK_THAT(only(w), Contains("/rho785.lua:2: warning: sph.material 'steel': rho0 = 7.85 kg/m^3 and mu = 8e10 Pa give "
                               "a shear wave speed sqrt(mu / rho0) = 1.01e5 m/s, above any solid's shear wave speed "
                               "(1 m/s to 2e4 m/s); is rho0 in g/cm^3? (the deck's units are SI)"));
}

TEST_CASE("the unit guessed is the one that brings the value nearest a typical one", "[plausible]") {
  CHECK_THAT(only(warnings_of("y12.lua", bar("7850", linear, "{ kind = 'von-mises', mu = 80e9, yield = 1.2 }"))),
             Contains("yield = 1.2 Pa is below any solid's yield stress (1e3 Pa to 1e11 Pa); is it in GPa?"));
  CHECK_THAT(only(warnings_of("y300.lua", bar("7850", linear, "{ kind = 'von-mises', mu = 80e9, yield = 300 }"))),
             Contains("yield = 300 Pa is below any solid's yield stress (1e3 Pa to 1e11 Pa); is it in MPa?"));
  CHECK_THAT(only(warnings_of("c46.lua", bar("7850", "{ kind = 'mie-grueneisen', C = 4.6, S = 1.49, Gamma = 2 }", von_mises))),
             Contains("C = 4.6 m/s is below any solid's or liquid's bulk sound speed (100 m/s to 3e4 m/s); is it in km/s?"));
  // far above: no unit to guess, the band and the units are said
  CHECK_THAT(only(warnings_of("mu_big.lua", bar("7850", linear, "{ kind = 'von-mises', mu = 8e20, yield = 1e9 }"))),
             Contains("mu = 8e+20 Pa is above any solid's shear modulus (1e5 Pa to 1e13 Pa) (the deck's units are SI)"));
}

TEST_CASE("plausible values, and fluids, draw no warning", "[plausible]") {
  CHECK(warnings_of("steel.lua", bar("7850", linear, von_mises)).empty());
  // a gas of small density, and a liquid: no strength, no density band
  const auto o = test::run_text("gas.lua", R"(local gas = sph.material{ name = "gas", rho0 = 0.125, eos = { kind = "ideal-gas", gamma = 1.4 } }
local water = sph.material{ name = "water", rho0 = 1000, eos = { kind = "tait", c0 = 10, gamma = 7 } }
local sim = sph.simulation{ dim = 1, max_steps = 2 }
sim:body{ name = "g", material = gas, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.001, e = 1 }
sim:body{ name = "w", material = water, shape = sph.segment{ from = 0.02, to = 0.03 }, dx = 0.001 }
sim:run()
)");
  INFO(o.message);
  REQUIRE(o.ok);
  CHECK(o.record.warnings.empty());
}

TEST_CASE("no shipped deck draws a warning", "[plausible]") {
  int decks = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SPHLUA_SOURCE_DIR) / "decks")) {
    if (entry.path().extension() != ".lua") continue;
    ++decks;
    test::DeckOptions dry;
    dry.dry_run = true;
    const auto o = test::run_deck(entry.path().string(), dry);
    INFO(entry.path().string() << ": " << o.message);
    CHECK(o.ok);
    CHECK(o.record.warnings.empty());
    for (const auto& w : o.record.warnings) UNSCOPED_INFO(w);
  }
  CHECK(decks >= 10);
}

TEST_CASE("the executable prints the warning and keeps it in summary.json", "[plausible]") {
  const fs::path dir = test::scratch_dir("plausible");
  const fs::path deck = test::write_file(dir / "mu80.lua", bar("7850", linear, "{ kind = 'von-mises', mu = 80, yield = 1e9 }"));
  const auto r = test::run_sphlua("'" + deck.string() + "' --out '" + (dir / "out").string() + "'");
  CHECK(r.status == 0);
  CHECK_THAT(r.err, Contains("mu80.lua:2: warning: sph.material 'steel': mu = 80 Pa is below"));
  const auto j = nlohmann::json::parse(test::read_file(dir / "out" / "summary.json"));
  REQUIRE(j["warnings"].size() == 1);
  CHECK_THAT(j["warnings"][0].get<std::string>(), Contains("mu = 80 Pa is below any solid's shear modulus"));
  CHECK(j["status"] == "ok");
}

TEST_CASE("every plausible band lies inside its parameter's valid range, its typical value inside the band", "[plausible]") {
  const auto check = [](const sphlua::ParamSpec& s) {
    if (!s.plausible) return;
    INFO(s.key);
    CHECK(s.plausible->lo < s.plausible->hi);
    CHECK(s.plausible->lo >= s.lo);
    CHECK(s.plausible->hi <= s.hi);
    CHECK(s.plausible->typical >= s.plausible->lo);
    CHECK(s.plausible->typical <= s.plausible->hi);
  };
  int banded = 0;
  for (const auto& m : sphlua::eos_models())
    for (const auto& s : m.params) check(s), banded += s.plausible ? 1 : 0;
  for (const auto& m : sphlua::strength_models()) {
    for (const auto& s : m.params) check(s), banded += s.plausible ? 1 : 0;
    CHECK((m.density.has_value() == (std::string(m.kind) != "none")));
  }
  CHECK(banded >= 6);  // K, C, and mu and the yield stress of each strength model
}
