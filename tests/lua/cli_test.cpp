// The sphlua executable as a user runs it: exit codes and the messages on
// stderr, which must quote the deck's file:line.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "support.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

std::string out_option(const fs::path& dir) { return " --out '" + dir.string() + "'"; }

}  // namespace

TEST_CASE("a misspelt option stops the deck with file:line and a suggestion", "[cli]") {
  const auto r = test::run_sphlua("decks/errors/misspelt_option.lua" + out_option(test::scratch_dir("out")));
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("decks/errors/misspelt_option.lua:6: sph.simulation: unknown option 'alpah' in "
                             "'viscosity' (did you mean 'alpha'? known: alpha, alpha_min, beta, decay, eta, shock_xi, switch)"));
}

TEST_CASE("an unknown command-line parameter lists the known ones", "[cli]") {
  const auto r = test::run_sphlua("tests/lua/decks/tiny.lua vv=3" + out_option(test::scratch_dir("out")));
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("unknown parameter 'vv'"));
  CHECK_THAT(r.err, Contains("known: av, correction, n, steps, tag, v0"));
  CHECK_THAT(r.err, Contains("tests/lua/decks/tiny.lua:2:"));
}

TEST_CASE("a wrong-typed override names the parameter", "[cli]") {
  const auto r = test::run_sphlua("tests/lua/decks/tiny.lua v0=abc" + out_option(test::scratch_dir("out")));
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("'v0=abc'"));
  CHECK_THAT(r.err, Contains("expected a number"));
}

TEST_CASE("overrides for a deck without sph.params are an error", "[cli]") {
  const fs::path out = test::scratch_dir("out");
  const auto r = test::run_sphlua("tests/lua/decks/no_params.lua v0=3" + out_option(out));
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("'v0=3'"));
  CHECK_THAT(r.err, Contains("sph.params"));
  CHECK_FALSE(fs::exists(out / "summary.json"));  // refused before anything ran
}

TEST_CASE("a syntax error names the line", "[cli]") {
  const auto r = test::run_sphlua("decks/errors/syntax_error.lua --dry-run");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("decks/errors/syntax_error.lua:4:"));
}

TEST_CASE("an impossible value names the option and the line", "[cli]") {
  const auto r = test::run_sphlua("decks/errors/negative_density.lua --dry-run");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("decks/errors/negative_density.lua:3: sph.material: option 'rho0' must be > 0, got -1"));
}

TEST_CASE("unknown enumeration values and over-long vectors are refused", "[cli]") {
  auto r = test::run_sphlua("decks/errors/unknown_enum.lua --dry-run");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("unknown_enum.lua:2: sph.simulation: option 'contact' must be one of "
                             "'compression-only', 'continuum', got 'glue'"));
  r = test::run_sphlua("decks/errors/wrong_vector.lua --dry-run");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("wrong_vector.lua:2: sph.simulation: option 'gravity' must be an array of 1 to 2 "
                             "numbers, got 3 values"));
}

TEST_CASE("a body whose shape holds no particle is named", "[cli]") {
  const auto r = test::run_sphlua("decks/errors/empty_body.lua --dry-run");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("empty_body.lua:5: sim:body: body 'speck': the shape holds no particle"));
}

TEST_CASE("an option only the engine refuses points at the call that set it", "[cli]") {
  const auto r = test::run_sphlua("decks/errors/engine_refusal.lua --dry-run");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("decks/errors/engine_refusal.lua:5: option 'output.fields'"));
  CHECK_THAT(r.err, Contains("no_such_field"));
}

TEST_CASE("a dry run (--dry-run) prints the pipeline and writes nothing", "[cli]") {
  const fs::path out = test::scratch_dir("dry") / "out";
  const auto r = test::run_sphlua("tests/lua/decks/tiny.lua --dry-run" + out_option(out));
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  CHECK_THAT(r.out, Contains("left"));   // the bodies and the pipeline, from describe()
  CHECK_THAT(r.out, Contains("right"));
  CHECK_THAT(r.out, !Contains("sphlua summary"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("a run writes summary.json with parameters, metrics and stats", "[cli]") {
  const fs::path out = test::scratch_dir("run");
  const auto r = test::run_sphlua("tests/lua/decks/tiny.lua v0=20 steps=4 tag=x" + out_option(out));
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("sphlua summary"));
  CHECK_THAT(r.out, Contains("series_length"));
  const auto j = nlohmann::json::parse(test::read_file(out / "summary.json"));
  CHECK(j["deck"] == "tests/lua/decks/tiny.lua");
  CHECK(j["parameters"]["v0"] == 20);
  CHECK(j["parameters"]["tag"] == "x");
  CHECK(j["parameters"]["av"] == true);
  CHECK(j["metrics"]["v0"] == 20.0);
  CHECK(j["metrics"]["steps"] == 4.0);
  CHECK(j["steps"] == 4);
  CHECK(j["particles"] == 20);
  CHECK(j["status"] == "ok");
  for (const char* key : {"wall_time_s", "particle_steps_per_second", "pair_interactions_per_second", "t_final",
                          "stop_reason", "pass_time_s"})
    CHECK(j.contains(key));
  CHECK_FALSE(fs::exists(out / "summary.json.tmp"));
}

TEST_CASE("a Lua error inside a callback stops the run with file:line and a traceback", "[cli]") {
  const fs::path out = test::scratch_dir("callback");
  const auto r = test::run_sphlua("decks/errors/callback_error.lua" + out_option(out));
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Contains("decks/errors/callback_error.lua:9: attempt to index a nil value (local 'probe')"));
  CHECK_THAT(r.err, Contains("stack traceback"));
  CHECK_THAT(r.out, !Contains("not reached"));
  // The failed run still leaves a summary, marked as failed.
  const auto j = nlohmann::json::parse(test::read_file(out / "summary.json"));
  CHECK(j["status"] == "lua_error");
  CHECK_THAT(j["error"].get<std::string>(), Contains("callback_error.lua:9"));
}

TEST_CASE("sphlua --version, and bad command lines", "[cli]") {
  auto r = test::run_sphlua("--version");
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Contains("sphlua "));
  r = test::run_sphlua("");
  CHECK(r.status == 2);
  r = test::run_sphlua("decks/errors/does_not_exist.lua --dry-run");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("does_not_exist.lua"));
  r = test::run_sphlua("tests/lua/decks/tiny.lua v0 --dry-run");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("name=value"));
}

TEST_CASE("a misspelt command-line option names the one meant", "[cli]") {
  auto r = test::run_sphlua("tests/lua/decks/tiny.lua --thread 1 --dry-run");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("sphlua: unknown option --thread (did you mean --threads?)"));
  CHECK_THAT(r.err, Contains("--help"));
  r = test::run_sphlua("tests/lua/decks/tiny.lua --dryrun --stesp=3");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("unknown option --dryrun (did you mean --dry-run?)"));
  CHECK_THAT(r.err, Contains("unknown option --stesp (did you mean --steps?)"));
  r = test::run_sphlua("tests/lua/decks/tiny.lua --zzzzzzzz --dry-run");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("unknown option --zzzzzzzz"));
  CHECK_THAT(r.err, !Contains("did you mean"));
}
