// The benchmark flags of the sphlua executable: --steps N and --threads N.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "parallel/threads.hpp"
#include "support.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

nlohmann::json summary_of(const fs::path& out) { return nlohmann::json::parse(test::read_file(out / "summary.json")); }

}  // namespace

TEST_CASE("cli: --steps N stops after N steps, overriding the deck's t_end and max_steps", "[cli][bench]") {
  // rods.lua ends at a t_end thousands of steps away
  fs::path out = test::scratch_dir("steps_tend");
  auto r = test::run_sphlua("decks/rods.lua n=20 --steps 7 --out '" + out.string() + "'");
  REQUIRE(r.status == 0);
  auto j = summary_of(out);
  CHECK(j["steps"] == 7);
  CHECK(j["stop_reason"] == "steps");
  // tiny.lua has max_steps = 10: --steps goes past it
  out = test::scratch_dir("steps_max");
  r = test::run_sphlua("tests/lua/decks/tiny.lua --steps 13 --out '" + out.string() + "'");
  REQUIRE(r.status == 0);
  j = summary_of(out);
  CHECK(j["steps"] == 13);
  CHECK(j["stop_reason"] == "steps");
  CHECK(j["metrics"]["steps"] == 13.0);
}

TEST_CASE("cli: --threads N sets the engine's threads and summary.json records them", "[cli][bench]") {
  const int want = sphlua::threads_available() ? 2 : 1;
  fs::path out = test::scratch_dir("threads");
  auto r = test::run_sphlua("tests/lua/decks/tiny.lua --threads 2 --out '" + out.string() + "'");
  REQUIRE(r.status == 0);
  CHECK(summary_of(out)["threads"] == want);
  CHECK_THAT(r.out, Contains(want == 2 ? "2 threads" : "1 thread"));
  out = test::scratch_dir("threads1");
  r = test::run_sphlua("tests/lua/decks/tiny.lua --threads 1 --out '" + out.string() + "'");
  REQUIRE(r.status == 0);
  CHECK(summary_of(out)["threads"] == 1);
}

TEST_CASE("bad --steps and --threads values are usage errors", "[cli][bench]") {
  for (const char* flag : {"--steps", "--threads"})
    for (const char* value : {"0", "-1", "x", "2.5"}) {
      const fs::path out = test::scratch_dir("bad_flag");
      const auto r = test::run_sphlua(std::string("tests/lua/decks/tiny.lua ") + flag + " " + value + " --out '" +
                                      out.string() + "'");
      INFO(flag << " " << value << ": " << r.err);
      CHECK(r.status == 2);
      CHECK_THAT(r.err, Contains(flag));
      CHECK_FALSE(fs::exists(out / "summary.json"));
    }
}
