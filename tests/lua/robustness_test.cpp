// Bad input and an honest record: bounds on what a deck may allocate, the
// dry run that counts instead of filling, names that would overwrite each
// other, the sandbox marker's near misses, messages without a location, and
// summary.json at every exit.
#include <catch2/catch.hpp>
#include <sys/resource.h>

#include <chrono>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support.hpp"

using Catch::Matchers::Contains;
using sphlua::lua::ErrorKind;
namespace fs = std::filesystem;

namespace {

std::string out_option(const fs::path& dir) { return " --out '" + dir.string() + "'"; }

nlohmann::json summary_of(const fs::path& dir) { return nlohmann::json::parse(test::read_file(dir / "summary.json")); }

// Line 1 of every deck below; their own text starts on line 3.
const char* const material = R"(local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
)";

}  // namespace

TEST_CASE("bounds: a body estimated above the memory bound is refused before it is filled", "[bounds]") {
  const auto r = test::run_text("huge.lua", std::string(material) + R"(
local sim = sph.simulation{ dim = 3, max_steps = 1 }
sim:body{ name = "block", material = al, dx = 1e-4,
          shape = sph.box{ min = { 0, 0, 0 }, max = { 0.1, 0.1, 0.1 } } }
)");
  REQUIRE_FALSE(r.ok);
  CHECK(r.kind == ErrorKind::Option);
  CHECK_THAT(r.message, Contains("huge.lua:4: sim:body: body 'block': about 1e+09 particles (its shape's volume / dx^3)"));
  CHECK_THAT(r.message, Contains("above the memory bound of"));
  CHECK_THAT(r.message, Contains("(half of this machine's"));
  CHECK_THAT(r.message, Contains("--max-memory MB"));
}

TEST_CASE("bounds: --max-particles and --max-memory set the bounds, summed over the deck's bodies", "[bounds]") {
  const std::string deck = std::string(material) + R"(
local sim = sph.simulation{ dim = 2, max_steps = 1 }
sim:body{ name = "a", material = al, dx = 1e-3, shape = sph.rectangle{ min = { 0, 0 }, max = { 0.1, 0.1 } } }
sim:body{ name = "b", material = al, dx = 1e-3, shape = sph.disc{ center = { 0.2, 0.05 }, radius = 0.04 } }
)";
  test::DeckOptions o;
  o.dry_run = true;
  o.max_particles = 14000;  // a: 10,000; b: 5,027 (pi 0.04^2 / 1e-6)
  auto r = test::run_text("two.lua", deck, o);
  REQUIRE_FALSE(r.ok);
  CHECK_THAT(r.message, Contains("two.lua:5: sim:body: body 'b': about 5.03e+03 particles (its shape's area / dx^2), "
                                 "1.5e+04 with the deck's other bodies: above the bound of 1.4e+04 particles"));
  o.max_particles = 16000;
  CHECK(test::run_text("two.lua", deck, o).ok);
  o.max_particles = 0;
  o.max_memory_mb = 1;  // 15,000 particles take some 10 MB
  r = test::run_text("two.lua", deck, o);
  REQUIRE_FALSE(r.ok);
  CHECK_THAT(r.message, Contains("above the memory bound of 1 MB (--max-memory 1)"));
}

TEST_CASE("bounds: a predicate is bounded by its box, before a single call", "[bounds]") {
  const auto r = test::run_text("pred.lua", std::string(material) + R"(
local calls = 0
local sim = sph.simulation{ dim = 3, max_steps = 1 }
sim:body{ name = "blob", material = al, dx = 1e-4,
          shape = sph.predicate{ min = { 0, 0, 0 }, max = { 0.1, 0.1, 0.1 },
                                 inside = function(x, y, z) calls = calls + 1; error("called") end } }
)");
  REQUIRE_FALSE(r.ok);
  CHECK_THAT(r.message, Contains("body 'blob': about 1e+09 particles (its predicate's box / dx^3: any site in the box may be inside)"));
  CHECK_THAT(r.message, !Contains("called"));
}

TEST_CASE("bounds: --dry-run counts a body without filling it", "[bounds]") {
  // 1e6 particles: filled, they would take 48 MB of positions and velocities
  // in the deck and over 1 GB in the engine. ctest runs each test case in a
  // process of its own, so the peak resident set is this deck's.
  const std::string deck = std::string(material) + R"(
local sim = sph.simulation{ dim = 3, max_steps = 1 }
sim:body{ name = "block", material = al, dx = 0.45e-3, shape = sph.box{ min = { 0, 0, 0 }, max = { 0.045, 0.045, 0.045 } },
          velocity = function(x, y, z) return 0, 0, -10 end }
sim:run()
)";
  test::DeckOptions o;
  o.dry_run = true;
  const auto peak_rss = [] {
    struct rusage u {};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) * 1024.0;
  };
  const double before = peak_rss();
  const auto r = test::run_text("dry.lua", deck, o);
  const double grown = peak_rss() - before;
  REQUIRE(r.ok);
  CHECK_THAT(r.out, Contains("scene: dim 3, 1000000 particles"));
  CHECK_THAT(r.out, Contains("block: 1000000 particles"));
  CHECK_THAT(r.out, Contains("note: the bodies were counted, not filled"));
  INFO("peak resident set grew by " << grown / 1e6 << " MB");
  CHECK(grown < 20e6);
}

TEST_CASE("names: two simulations of one name are refused", "[names]") {
  const auto r = test::run_text("twice.lua", std::string(material) + R"(
local a = sph.simulation{ dim = 1, name = "run1", max_steps = 1 }
local b = sph.simulation{ dim = 1, name = "run1", max_steps = 1 }
)");
  REQUIRE_FALSE(r.ok);
  CHECK(r.kind == ErrorKind::Option);
  CHECK_THAT(r.message, Contains("twice.lua:4: sph.simulation: option 'name' 'run1' is already the name of the "
                                 "simulation at "));
  CHECK_THAT(r.message, Contains("twice.lua:3"));
  CHECK_THAT(r.message, Contains("overwrite each other's output"));
}

TEST_CASE("overlap: coincident bodies are refused with both deck lines", "[names]") {
  const auto r = test::run_text("overlap.lua", std::string(material) + R"(
local sim = sph.simulation{ dim = 2, max_steps = 1 }
sim:body{ name = "plate", material = al, dx = 1e-3, shape = sph.rectangle{ min = { 0, 0 }, max = { 0.02, 0.01 } } }
sim:body{ name = "punch", material = al, dx = 1e-3, shape = sph.rectangle{ min = { 0.017, 0.006 }, max = { 0.027, 0.016 } } }
sim:run()
)");
  REQUIRE_FALSE(r.ok);
  CHECK(r.kind == ErrorKind::Option);
  CHECK_THAT(r.message, Contains("overlap.lua:5: option 'shape': body 'punch': 12 particle(s) coincide with particles "
                                 "of body 'plate' (added at "));
  CHECK_THAT(r.message, Contains("overlap.lua:4), closer than 1 % of the smaller spacing"));
}

TEST_CASE("messages: error(nil) in a callback still says where", "[messages]") {
  const auto r = test::run_text("nil_error.lua", std::string(test::bar_1d) + R"(
sim:on_step{ function(s) if s.step == 2 then error(nil) end end }
sim:run()
)");
  REQUIRE_FALSE(r.ok);
  CHECK(r.kind == ErrorKind::Script);
  CHECK_THAT(r.message, Contains("nil_error.lua:6: (error object is a nil value)"));
  const auto table = test::run_text("table_error.lua", "error({})\n");
  CHECK_THAT(table.message, Contains("table_error.lua:1: (error object is a table value)"));
  const auto empty = test::run_text("empty_error.lua", "local x = 1\nerror('', 0)\n");
  CHECK_THAT(empty.message, Contains("empty_error.lua:2: (empty error message)"));
}

TEST_CASE("sandbox marker: near misses enable the sandbox or are refused, never ignored", "[sandbox]") {
  auto sandboxed = [](const std::string& text) {
    test::DeckOptions o;
    o.dry_run = true;
    const auto r = test::run_text("marker.lua", text + "\nassert(sph.sandboxed, 'not sandboxed')\n", o);
    INFO(r.message);
    return r.ok;
  };
  CHECK(sandboxed("-- sphlua: sandbox"));
  CHECK(sandboxed("-- SPHLUA: SANDBOX"));
  CHECK(sandboxed("--Sphlua : Sandbox  "));
  CHECK(sandboxed("-- sphlua sandbox"));
  CHECK(sandboxed("-- An untrusted deck.\n\n-- sphlua: sandbox"));  // on line 3, before any code
  CHECK(sandboxed("#!/usr/bin/env sphlua\n-- sphlua: sandbox"));
  auto refused = [](const std::string& text, const char* words) {
    const auto r = test::run_text("marker.lua", text);
    CHECK_FALSE(r.ok);
    CHECK(r.kind == ErrorKind::Usage);
    CHECK_THAT(r.message, Contains(words));
    CHECK_THAT(r.message, Contains("Write '-- sphlua: sandbox' before the deck's first line of code"));
  };
  refused("local x = 1\n-- sphlua: sandbox\n", "marker.lua:2: the sandbox marker comes after the deck's first line of code");
  refused("-- sphlua: sandbox off\n", "marker.lua:1: this line reads as a sandbox marker but is not one: '-- sphlua: sandbox off'");
  refused("-- sphlua: sandboxed\n", "marker.lua:1: this line reads as a sandbox marker");
  // Usage lines in a deck's header are not markers.
  CHECK(test::run_text("usage.lua", "-- sphlua usage.lua --sandbox\n-- sphlua decks/x.lua v0=3\nlocal x = 1\n").ok);
}

TEST_CASE("sandbox: package.path is a string, and setting it has no effect", "[sandbox]") {
  test::DeckOptions o;
  o.sandbox.enabled = true;
  const fs::path dir = test::scratch_dir("pkg");
  test::write_file(dir / "elsewhere.lua", "return 1\n");
  const auto r = test::run_text("pkg.lua", R"(
assert(type(package.path) == "string", "package.path is " .. type(package.path))
package.path = ")" + (dir / "?.lua").string() + R"(;" .. package.path
local ok, err = pcall(require, "elsewhere")
assert(not ok and err:find("deck's folder only"), tostring(err))
)", o);
  INFO(r.message);
  CHECK(r.ok);
}

TEST_CASE("summary: a callback error records the status, the step reached and the failing step", "[summary]") {
  const fs::path out = test::scratch_dir("cb_out");
  // An earlier run's summary in the directory must not survive as "ok".
  test::write_file(out / "summary.json", R"({"status": "ok", "steps": 999})");
  const fs::path deck = test::write_file(test::scratch_dir("cb") / "cb.lua", std::string(material) + R"(
local sim = sph.simulation{ dim = 1, name = "cb", max_steps = 50 }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.01 / 40, velocity = { 10 } }
sim:on_step{ function(s) if s.step == 17 then error("boom") end end }
sim:run()
)");
  const auto r = test::run_sphlua("'" + deck.string() + "'" + out_option(out));
  CHECK(r.status == 1);
  const auto j = summary_of(out);
  CHECK(j["status"] == "lua_error");
  CHECK(j["steps"] == 17);
  CHECK(j["failed_step"] == 17);
  CHECK(j["t_final"].get<double>() > 0);
  CHECK(j["particles"] == 40);
  CHECK(j["wall_time_s"].get<double>() > 0);
  CHECK_THAT(j["error"].get<std::string>(), Contains("cb.lua:5: boom"));
}

TEST_CASE("summary: a numerical failure records numerical, the step and the particles", "[summary]") {
  const fs::path out = test::scratch_dir("rho_out");
  const auto r = test::run_sphlua("tests/faults/rod.lua case=rho" + out_option(out));
  CHECK(r.status == 3);
  const auto j = summary_of(out);
  CHECK(j["status"] == "numerical");
  CHECK(j["particles"] == 40);
  CHECK(j["steps"].get<long>() >= 1);
  CHECK(j["failed_step"] == j["steps"]);
}

TEST_CASE("exit codes: a second sim:run() after output was written is exit 1, not 2", "[summary]") {
  const fs::path out = test::scratch_dir("twice_out");
  const fs::path deck = test::write_file(test::scratch_dir("twice") / "twice.lua", std::string(test::bar_1d) + R"(
sim:run()
sim:run()
)");
  const auto r = test::run_sphlua("'" + deck.string() + "'" + out_option(out));
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Contains("twice.lua:7: sim:run: was already called for this simulation"));
  const auto j = summary_of(out);
  CHECK(j["status"] == "lua_error");
  CHECK(j["steps"] == 4);  // the first run's
}

TEST_CASE("cli: non-numbers and out-of-range numbers are answered briefly", "[cli]") {
  const std::string deck = "tests/lua/decks/tiny.lua --dry-run ";
  auto r = test::run_sphlua(deck + "--threads abc");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("--threads: must be a positive integer, got 'abc'"));
  CHECK(r.err.size() < 200);
  r = test::run_sphlua(deck + "--threads 0");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("must be a positive integer, got '0'"));
  r = test::run_sphlua(deck + "--threads 100000");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("must be at most 4096, got '100000'"));
  r = test::run_sphlua(deck + "--steps 1.5");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("--steps: must be a positive integer, got '1.5'"));
  r = test::run_sphlua(deck + "--max-memory -3");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("must be a positive number, got '-3'"));
  r = test::run_sphlua(deck + "--max-particles nan");
  CHECK(r.status == 2);
  // Integers in exponent notation are integers.
  CHECK(test::run_sphlua(deck + "--steps 1e3 --sandbox-instructions 1e10").status == 0);
}

TEST_CASE("restart: throughput and counters are this process's, cumulative figures apart", "[summary]") {
  const fs::path out = test::scratch_dir("ckpt_out");
  const fs::path deck = test::write_file(test::scratch_dir("ckpt") / "ckpt.lua", std::string(material) + R"(
local sim = sph.simulation{ dim = 1, name = "ck", max_steps = 60, neighbour_skin = 0 }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.01 / 40, velocity = { 10 } }
sim:checkpoint{ every = 1e-7, keep = 100 }
sim:run()
)");
  auto r = test::run_sphlua("'" + deck.string() + "'" + out_option(out));
  REQUIRE(r.status == 0);
  const auto whole = summary_of(out);
  CHECK(whole["restarted_from_step"] == 0);
  CHECK(whole["steps_run"] == 60);
  fs::path middle;
  long middle_step = 0;
  for (const auto& f : fs::directory_iterator(out / "checkpoints")) {
    const long step = std::stol(f.path().stem().string().substr(3));
    if (step > 20 && step < 40) { middle = f.path(); middle_step = step; }
  }
  REQUIRE(!middle.empty());
  const fs::path saved = test::scratch_dir("ckpt_saved") / "saved.ckpt";
  fs::copy_file(middle, saved);
  r = test::run_sphlua("'" + deck.string() + "'" + out_option(out) + " --restart '" + saved.string() + "'");
  REQUIRE(r.status == 0);
  const auto j = summary_of(out);
  CHECK(j["steps"] == 60);
  CHECK(j["restarted_from_step"] == middle_step);
  CHECK(j["steps_run"] == 60 - middle_step);
  // skin 0: one rebuild per force evaluation, so the counts are exact.
  CHECK(j["neighbour_rebuilds"] == 60 - middle_step + 1);  // its steps, and the restore's
  CHECK(j["cumulative"]["neighbour_rebuilds"] == whole["neighbour_rebuilds"].get<long>() + 1);
  CHECK(j["cumulative"]["steps"] == 60);
  const double rate = j["particle_steps_per_second"].get<double>();
  const double own = 40.0 * (60 - middle_step) / j["wall_time_s"].get<double>();
  CHECK(rate == Approx(own).epsilon(1e-9));

  // Into another directory, the output it continues is not there: refused.
  const fs::path elsewhere = test::scratch_dir("ckpt_elsewhere");
  r = test::run_sphlua("'" + deck.string() + "'" + out_option(elsewhere) + " --restart '" + saved.string() + "'");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("sphlua: --restart: checkpoint " + saved.string() + " continues the output of simulation 'ck'"));
  CHECK_THAT(r.err, Contains("snapshots it lists are missing"));
  CHECK_THAT(r.err, Contains("give --out the directory of the run that wrote the checkpoint"));
  CHECK_FALSE(fs::exists(elsewhere / "summary.json"));  // refused before anything ran
}

TEST_CASE("names: simulations without a name get the deck's, made unique", "[names]") {
  const auto r = test::run_text("many.lua", std::string(material) + R"(
local a = sph.simulation{ dim = 1, max_steps = 1 }
local b = sph.simulation{ dim = 1, max_steps = 1 }
local c = sph.simulation{ dim = 1, max_steps = 1, name = "many_3" }
local d = sph.simulation{ dim = 1, max_steps = 1 }
assert(a.name == "many" and b.name == "many_2" and d.name == "many_4", a.name .. " " .. b.name .. " " .. d.name)
)");
  INFO(r.message);
  CHECK(r.ok);
  const auto clash = test::run_text("clash.lua", std::string(material) + R"(
local a = sph.simulation{ dim = 1, max_steps = 1 }
local b = sph.simulation{ dim = 1, max_steps = 1, name = "clash" }
)");
  CHECK_THAT(clash.message, Contains("clash.lua:4: sph.simulation: option 'name' 'clash' is already the name of the simulation at"));
}
