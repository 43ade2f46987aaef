// The host API (sphlua/deck.hpp, sphlua/api/*): what a program embedding
// sphlua does, written against the public headers only. Decks in process with
// parameters, host functions and host callbacks; results as C++ values;
// typed errors with the executable's messages; several runs in one process,
// one after another and side by side on threads, each equal to its serial run.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

#include <sphlua/sphlua.hpp>

#include "support.hpp"

using Catch::Matchers::Contains;

namespace {

const std::string kSource = SPHLUA_SOURCE_DIR;
const std::string kRods = kSource + "/decks/rods.lua";

// The rods deck, coarse and short: a fraction of a second.
sphlua::Deck coarse_rods(double v0) {
  sphlua::Deck deck(kRods);
  deck.set("n", 40).set("v0", v0).set("t_end_factor", 1.2);
  return deck;
}

// Everything a run leaves, bit for bit.
void require_same(const sphlua::DeckResult& a, const sphlua::DeckResult& b) {
  REQUIRE(a.metrics == b.metrics);
  REQUIRE(a.parameters == b.parameters);
  const auto& sa = a.simulation();
  const auto& sb = b.simulation();
  REQUIRE(sa.series().size() == sb.series().size());
  for (const auto& [name, s] : sa.series()) {
    INFO(name);
    REQUIRE(s.t == sb.series(name).t);
    REQUIRE(s.value == sb.series(name).value);
  }
  REQUIRE(sa.fields() == sb.fields());
  for (const std::string& f : sa.fields()) {
    INFO(f);
    REQUIRE(sa.field(f) == sb.field(f));
  }
}

struct HostFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace

TEST_CASE("a deck runs in process: parameters in, metrics, series and final fields out", "[host]") {
  const sphlua::DeckResult r = coarse_rods(10.0).run();
  CHECK(std::get<long long>(r.parameters.at("n")) == 40);
  CHECK(std::get<double>(r.parameters.at("v0")) == 10.0);
  REQUIRE(r.stats);
  CHECK(r.stats->stop_reason == "t_end");
  // Elastic rods: the kinetic energy comes back (the deck's own metric and the series agree).
  const auto& sim = r.simulation("rods");
  const auto& ke = sim.series("ke");
  REQUIRE(ke.value.size() == static_cast<std::size_t>(r.stats->steps) + 1);  // step 0 too
  CHECK(r.metric("ke_recovery") == ke.value.back() / ke.value.front());
  CHECK(r.metric("ke_recovery") > 0.9);
  // The final fields: 2 x 40 particles, each rod back at the reversed speed.
  const std::vector<double> vx = sim.field("vx");
  REQUIRE(vx.size() == 80);
  const std::vector<double> left = sim.field("vx", {sim.state().body_index("left"), 0, -1});
  double mean = 0;
  for (double v : left) mean += v / static_cast<double>(left.size());
  CHECK(mean == Approx(-10.0).epsilon(0.05));
  CHECK(sim.state().momentum()[0] == Approx(0.0).margin(1e-9));
  CHECK_THAT(r.summary_json(), Contains("\"ke_recovery\""));
  CHECK_THROWS_WITH(r.metric("ke_recovry"), Contains("reported no metric 'ke_recovry'"));
}

TEST_CASE("host functions: sph.host.<name> with values both ways, and their errors at the deck's line", "[host]") {
  auto deck = sphlua::Deck::from_source(R"(
local a, b, c = sph.host.scale(3, { 1, 2.5 }, "x")
assert(a == 6 and b[2] == 7.5 and c == "xx", "host results")
assert(sph.host.nothing() == nil)
sph.host.fail()
)", "inline.lua");
  deck.function("scale", [](const std::vector<sphlua::HostValue>& args) {
    const long long k = std::get<long long>(args.at(0));
    std::vector<double> v = std::get<std::vector<double>>(args.at(1));
    for (double& x : v) x *= static_cast<double>(k);
    return std::vector<sphlua::HostValue>{2 * k, v, std::get<std::string>(args.at(2)) + "x"};
  });
  deck.function("nothing", [](const std::vector<sphlua::HostValue>&) { return std::vector<sphlua::HostValue>{}; });
  deck.function("fail", [](const std::vector<sphlua::HostValue>&) -> std::vector<sphlua::HostValue> {
    throw std::runtime_error("the host says no");
  });
  try {
    deck.run();
    FAIL("the deck should have failed");
  } catch (const sphlua::DeckScriptError& e) {
    CHECK_THAT(e.what(), Contains("inline.lua:5: sph.host.fail: the host says no"));
    CHECK(e.exit_code() == 1);
  }
  // A typo names what the host registered.
  auto typo = sphlua::Deck::from_source("sph.host.scal(1)\n", "typo.lua");
  typo.function("scale", [](const std::vector<sphlua::HostValue>&) { return std::vector<sphlua::HostValue>{}; });
  CHECK_THROWS_WITH(typo.run(), Contains("typo.lua:1: sph.host: no host function 'scal' (did you mean 'scale'?"));
}

TEST_CASE("host step callbacks see every step, record series, stop the run, and their exceptions come back", "[host]") {
  long calls = 0;
  sphlua::Deck deck = coarse_rods(10.0);
  deck.on_step(2, [&calls](sphlua::StepView& s) {
    ++calls;
    s.record("host_ke", s.kinetic_energy());
    if (s.step() >= 20) s.stop("host stop");
  });
  const sphlua::DeckResult r = deck.run();
  REQUIRE(r.stats);
  CHECK(r.stats->stop_reason == "host stop");
  CHECK(r.stats->steps == 20);
  CHECK(calls == 11);  // steps 0, 2, ..., 20
  const auto& host_ke = r.simulation().series("host_ke");
  const auto& ke = r.simulation().series("ke");  // the deck's own, every step
  REQUIRE(host_ke.value.size() == 11);
  CHECK(host_ke.value.back() == ke.value.back());

  sphlua::Deck failing = coarse_rods(10.0);
  failing.on_step(1, [](sphlua::StepView& s) {
    if (s.step() == 3) throw HostFailure("stop at 3");
  });
  CHECK_THROWS_AS(failing.run(), HostFailure);
}

TEST_CASE("deck errors are typed and carry the messages the executable prints", "[host]") {
  const auto dir = test::scratch_dir("host_errors");
  const auto bad = test::write_file(dir / "bad.lua", std::string(test::bar_1d) + "sim:plane{ point = { 0 } }\n");
  const auto exe = test::run_sphlua(bad.string() + " --dry-run");
  REQUIRE(exe.status == 2);
  try {
    sphlua::Deck(bad.string()).dry_run().run();
    FAIL("the deck should have failed");
  } catch (const sphlua::DeckOptionError& e) {
    CHECK(exe.err == std::string(e.what()) + "\n");
    CHECK(e.exit_code() == 2);
  }
  CHECK_THROWS_AS(sphlua::Deck::from_source("local x = \n", "syntax.lua").run(), sphlua::DeckSyntaxError);
  CHECK_THROWS_AS(sphlua::Deck(kRods).set("nn", 3).run(), sphlua::DeckOptionError);
  CHECK_THROWS_AS(sphlua::Deck(kRods).arguments({"n"}).run(), sphlua::DeckUsageError);
  // A deck that fails after its run still hands back what it reported.
  try {
    sphlua::Deck::from_source(std::string(test::bar_1d) + "sim:run()\nsim:report('done', 1)\nerror('late')\n", "late.lua")
        .run();
    FAIL("the deck should have failed");
  } catch (const sphlua::DeckScriptError& e) {
    REQUIRE(e.partial());
    CHECK(e.partial()->metrics.at("done") == 1.0);
    CHECK(e.partial()->stats.has_value());
    // How it failed, as the executable's summary says it.
    REQUIRE(e.partial()->failure);
    CHECK(*e.partial()->failure == sphlua::DeckErrorKind::Script);
    CHECK_FALSE(e.partial()->running);
    CHECK_THAT(e.partial()->summary_json(), Contains("\"status\": \"lua_error\""));
  }
  CHECK(sphlua::DeckInterruptedError("stopped").exit_code() == 6);
}

TEST_CASE("the host's bounds refuse a deck's bodies before they are filled, as --max-particles and --max-memory do", "[host]") {
  // The rods deck at n = 40: 80 particles in two bodies.
  try {
    coarse_rods(10.0).max_particles(60).run();
    FAIL("the second rod should have been refused");
  } catch (const sphlua::DeckOptionError& e) {
    CHECK_THAT(e.what(), Contains("body 'right'") && Contains("80 with the deck's other bodies") &&
                             Contains("above the bound of 60 particles (Deck::max_particles(N))"));
    REQUIRE(e.partial());
    CHECK_FALSE(e.partial()->run_attempted);
  }
  // The message names the host's way of raising the bound, not the executable's options.
  CHECK_THROWS_WITH(coarse_rods(10.0).max_memory(1e-3).run(),
                    Contains("above the memory bound of 1 kB (Deck::max_memory(0.001))") &&
                        Contains("raise the bound with Deck::max_memory(MB)") && !Contains("--max"));
  CHECK_THROWS_WITH(coarse_rods(10.0).max_memory(1e-3).bound_spelling("max_particles=N", "max_memory=MB").run(),
                    Contains("(max_memory=0.001)") && Contains("raise the bound with max_memory=MB"));
  const sphlua::DeckResult r = coarse_rods(10.0).max_particles(80).max_memory(100).run();
  CHECK(r.stats->particles == 80);
}

TEST_CASE("runs share nothing: again, one after another, and on two threads at once, equal to the serial runs", "[host]") {
  const sphlua::Deck slow = coarse_rods(10.0), fast = coarse_rods(25.0);
  const sphlua::DeckResult a = slow.run(), b = fast.run();
  REQUIRE(a.metric("ke_recovery") != b.metric("ke_recovery"));
  require_same(slow.run(), a);  // the same Deck runs again from scratch

  sphlua::DeckResult ta, tb;
  std::exception_ptr ea, eb;
  std::thread t1([&] {
    try { ta = slow.run(); } catch (...) { ea = std::current_exception(); }
  });
  std::thread t2([&] {
    try { tb = fast.run(); } catch (...) { eb = std::current_exception(); }
  });
  t1.join();
  t2.join();
  if (ea) std::rethrow_exception(ea);
  if (eb) std::rethrow_exception(eb);
  require_same(ta, a);
  require_same(tb, b);
}

TEST_CASE("a scene built and run in C++ alone: the engine's API without Lua", "[host]") {
  sphlua::SceneSpec scene;
  scene.dim = 1;
  scene.t_end = 2e-5;
  scene.correction.kind = sphlua::CorrectionKind::Off;
  sphlua::MaterialSpec al;
  al.name = "al";
  al.rho0 = 2700;
  al.eos = sphlua::EosSpec::of("linear", {{"K", 70e9}});
  scene.materials.push_back(al);
  const double dx = 0.1 / 40;
  for (int side = 0; side < 2; ++side) {
    sphlua::BodySpec b;
    b.name = side == 0 ? "left" : "right";
    b.dx = dx;
    b.x = sphlua::lattice_fill(*sphlua::make_segment(side == 0 ? -0.1 : 0.0, side == 0 ? 0.0 : 0.1), 1, dx);
    b.v.assign(b.x.size(), sphlua::Vec3{side == 0 ? 10.0 : -10.0, 0, 0});
    scene.bodies.push_back(std::move(b));
  }
  auto sim = sphlua::Simulation::create(scene);
  sim->add_hook(1, [](sphlua::StepView& s) { s.record("ke", s.kinetic_energy()); });
  const sphlua::RunStats stats = sim->run();
  CHECK(stats.particles == 80);
  CHECK(stats.stop_reason == "t_end");
  // Momentum is conserved to round-off; the rods have met and are pushing apart.
  const double scale = 2700 * 0.1 * 10.0;
  CHECK(std::abs(sim->state().momentum()[0]) < 1e-12 * scale);
  CHECK(sim->series().at("ke").value.back() < sim->series().at("ke").value.front());
}
