// The deck API in process (DeckRunner): parameters, shapes, bodies, callbacks,
// results after the run, and the errors of each.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <filesystem>

#include "support.hpp"

using Catch::Matchers::Contains;
using sphlua::lua::ErrorKind;
using test::bar_1d;
using test::run_deck;
using test::run_text;

namespace {

// Asserts that the deck failed with kind `kind` and returns its message.

}  // namespace

TEST_CASE("parameters take their defaults and the command line's overrides", "[params]") {
  auto o = run_deck("tests/lua/decks/tiny.lua");
  REQUIRE(o.ok);
  CHECK(std::get<long long>(o.record.parameters.at("v0")) == 10);
  CHECK(o.record.metrics.at("v0") == 10.0);

  o = run_deck("tests/lua/decks/tiny.lua", test::with({{"v0", "20"}, {"steps", "4"}, {"av", "false"}, {"tag", "a b"}}));
  REQUIRE(o.ok);
  CHECK(std::get<long long>(o.record.parameters.at("v0")) == 20);
  CHECK(std::get<bool>(o.record.parameters.at("av")) == false);
  CHECK(std::get<std::string>(o.record.parameters.at("tag")) == "a b");
  CHECK(o.record.metrics.at("v0") == 20.0);
  CHECK(o.record.metrics.at("steps") == 4.0);
  REQUIRE(o.record.stats.has_value());
  CHECK(o.record.stats->steps == 4);
}

TEST_CASE("a number override of an integer default may be fractional", "[params]") {
  const auto o = run_deck("tests/lua/decks/tiny.lua", test::with({{"v0", "12.5"}, {"steps", "2"}}));
  REQUIRE(o.ok);
  CHECK(std::get<double>(o.record.parameters.at("v0")) == 12.5);
}

TEST_CASE("parameter errors", "[params]") {
  CHECK_THAT(failure(run_text("twice.lua", "sph.params{ a = 1 }\nsph.params{ b = 2 }\n")),
             Contains("twice.lua:2: sph.params: may be called only once (parameters were declared at"));
  CHECK_THAT(failure(run_text("undeclared.lua", "local p = sph.params{ v0 = 1 }\nlocal x = p.v00\n")),
             Contains("undeclared.lua:2: sph.params: unknown parameter 'v00' (did you mean 'v0'? known: v0)"));
  CHECK_THAT(failure(run_text("table.lua", "sph.params{ v = {1, 2} }\n")),
             Contains("parameter 'v' has a default of type table"));
  CHECK_THAT(failure(run_text("dup.lua", "sph.params{ v = 1 }\n", test::with({{"v", "1"}, {"v", "2"}}))),
             Contains("parameter 'v' is given twice"));
  CHECK_THAT(failure(run_text("bool.lua", "sph.params{ av = true }\n", test::with({{"av", "yes"}}))),
             Contains("'av=yes': expected true or false"));
  // A deck without sph.params and without a run: the overrides are still refused.
  CHECK_THAT(failure(run_text("none.lua", "local x = 1\n", test::with({{"v", "1"}})), ErrorKind::Usage),
             Contains("never calls sph.params"));
}

TEST_CASE("a callback's series and the final state are readable after the run", "[hooks]") {
  const auto o = run_text("series.lua", std::string(bar_1d) + R"(
local calls = 0
sim:on_step{ every = 1, fn = function(s)
  calls = calls + 1
  s:record("step", s.step)
  s:record("mass", s:sum("m", bar))
end }
sim:run()
local t, v = sim:series("step")
assert(#t == #v and #t == calls, "one record per call")
for i = 2, #t do assert(t[i] >= t[i - 1]) end
local s = sim:state()
sim:report("calls", calls)
sim:report("last_step", v[#v])
sim:report("final_step", s.step)
sim:report("count", s:count("bar"))
sim:report("first3", #s:values("x", { body = bar, first = 1, count = 3 }))
sim:report("p_len", #s:momentum())
)");
  REQUIRE(o.ok);
  const auto& m = o.record.metrics;
  CHECK(m.at("calls") >= 4);
  CHECK(m.at("final_step") == 4);
  CHECK(m.at("last_step") == 4);
  CHECK(m.at("count") == 10);
  CHECK(m.at("first3") == 3);
  CHECK(m.at("p_len") == 3);
}

TEST_CASE("errors inside callbacks carry the callback's file:line", "[hooks]") {
  auto msg = failure(run_text("cb_lua.lua", std::string(bar_1d) + R"(
sim:on_step{ function(s)
  error("deliberate")
end }
sim:run()
)"),
                     ErrorKind::Script);
  CHECK_THAT(msg, Contains("cb_lua.lua:7: deliberate"));
  CHECK_THAT(msg, Contains("stack traceback"));

  // A binding error inside a callback: a clean message at the callback's line.
  msg = failure(run_text("cb_api.lua", std::string(bar_1d) + R"(
sim:on_step{ function(s) return s:kinetic_energy("nobody") end }
sim:run()
)"),
                ErrorKind::Script);
  CHECK_THAT(msg, Contains("cb_api.lua:6: s:kinetic_energy: unknown body 'nobody' (known: bar)"));
  CHECK_THAT(msg, !Contains("stack traceback"));

  msg = failure(run_text("cb_field.lua", std::string(bar_1d) + R"(
sim:on_step{ function(s) return s:max("rhoo") end }
sim:run()
)"),
                ErrorKind::Script);
  CHECK_THAT(msg, Contains("cb_field.lua:6: s:max: unknown field 'rhoo' (did you mean 'rho'?"));
}

TEST_CASE("a view kept beyond its callback is refused", "[hooks]") {
  // After the run: an error of the deck's code (exit 1), not "nothing ran".
  const auto msg = failure(run_text("stale.lua", std::string(bar_1d) + R"(
local kept
sim:on_step{ function(s) kept = s end }
sim:run()
local t = kept.time
)"), ErrorKind::Script);
  CHECK_THAT(msg, Contains("stale.lua:9:"));
  CHECK_THAT(msg, Contains("callback that has returned"));
}

TEST_CASE("a callback can stop the run", "[hooks]") {
  const auto o = run_text("stop.lua", std::string(bar_1d) + R"(
sim:on_step{ function(s) if s.step >= 2 then s:stop("enough") end end }
local stats = sim:run()
sim:report("steps", stats.steps)
assert(stats.stop_reason == "enough", stats.stop_reason)
)");
  REQUIRE(o.ok);
  CHECK(o.record.metrics.at("steps") == 2);
}

TEST_CASE("sim:run() returns every figure of the engine's RunStats, by the names of its list", "[hooks]") {
  const auto o = run_text("stats.lua", std::string(bar_1d) + R"(
local stats = sim:run()
for _, key in ipairs{ "wall_time_s", "steps", "steps_run", "first_step", "particles", "particle_steps_per_second",
                      "pair_interactions_per_second", "t_final", "stop_reason", "threads", "neighbour_rebuilds",
                      "cumulative_neighbour_rebuilds", "cumulative_wall_time_s", "pass_time_s" } do
  assert(stats[key] ~= nil, "sim:run() lacks " .. key)
end
assert(math.type(stats.steps) == "integer" and math.type(stats.threads) == "integer")
assert(stats.steps_run == stats.steps and stats.first_step == 0)
assert(type(stats.pass_time_s) == "table" and type(stats.stop_reason) == "string")
sim:report("threads", stats.threads)
)");
  REQUIRE(o.ok);
  CHECK(o.record.metrics.at("threads") >= 1);
}

TEST_CASE("on_step options are checked", "[hooks]") {
  CHECK_THAT(failure(run_text("every.lua", std::string(bar_1d) + "sim:on_step{ every = 0, function() end }\n")),
             Contains("every.lua:5: sim:on_step: option 'every' must be >= 1, got 0"));
  CHECK_THAT(failure(run_text("nofn.lua", std::string(bar_1d) + "sim:on_step{ every = 2 }\n")),
             Contains("expects a function"));
  CHECK_THAT(failure(run_text("evry.lua", std::string(bar_1d) + "sim:on_step{ evry = 2, function() end }\n")),
             Contains("unknown option 'evry' (did you mean 'every'?"));
}

TEST_CASE("a dry run describes the scene and ends the deck at sim:run", "[run]") {
  test::DeckOptions options;
  options.dry_run = true;
  const auto o = run_deck("tests/lua/decks/tiny.lua", options);
  REQUIRE(o.ok);
  CHECK_THAT(o.out, Contains("left"));
  CHECK(o.record.metrics.empty());  // nothing after sim:run() ran
  CHECK_FALSE(o.record.run_attempted);
}

TEST_CASE("results before the run, and running twice, are errors", "[run]") {
  CHECK_THAT(failure(run_text("early.lua", std::string(bar_1d) + "sim:series('x')\n")),
             Contains("early.lua:5: sim:series: sim:series() is available only after sim:run()"));
  // After a run these are errors of the deck's code (exit 1): output was written.
  CHECK_THAT(failure(run_text("twice.lua", std::string(bar_1d) + "sim:run()\nsim:run()\n"), ErrorKind::Script),
             Contains("twice.lua:6: sim:run: was already called"));
  CHECK_THAT(failure(run_text("late.lua", std::string(bar_1d) + "sim:run()\nsim:on_step{ function() end }\n"),
                     ErrorKind::Script),
             Contains("late.lua:6: sim:on_step: callbacks must be registered before sim:run()"));
  CHECK_THAT(failure(run_text("noseries.lua", std::string(bar_1d) + "sim:run()\nsim:series('kee')\n"), ErrorKind::Script),
             Contains("no series 'kee' was recorded (none known)"));
}

TEST_CASE("simulation options are checked", "[options]") {
  const auto sim = [](const std::string& options) {
    return failure(run_text("sim.lua", "\nsph.simulation{ " + options + " }\n"));
  };
  CHECK_THAT(sim("dim = 4, t_end = 1"), Contains("sim.lua:2: sph.simulation: option 'dim' must be 1, 2 or 3, got 4"));
  CHECK_THAT(sim("t_end = 1"), Contains("missing required option 'dim'"));
  CHECK_THAT(sim("dim = 1"), Contains("needs 't_end'"));
  CHECK_THAT(sim("dim = 1, t_end = 0"), Contains("option 't_end' must be > 0, got 0"));
  CHECK_THAT(sim("dim = 1, t_end = 1, hdx = 0"), Contains("option 'hdx' must be > 0, got 0"));
  CHECK_THAT(sim("dim = 1, t_end = 1, cfl = 1.2"), Contains("option 'cfl' must be in (0, 1], got 1.2"));
  CHECK_THAT(sim("dim = 1, t_end = 1, hxd = 1.2"), Contains("unknown option 'hxd' (did you mean 'hdx'?"));
  CHECK_THAT(sim("dim = 1, t_end = 1, kernel = 'wendland'"),
             Contains("must be one of 'cubic-spline', 'wendland-c2', got 'wendland'"));
  CHECK_THAT(sim("dim = 1, t_end = 1, correction = { kind = 'shaw-reid', form = 'exact' }"),
             Contains("option 'correction.form' must be one of 'paper', 'shepard', 'conservative'"));
  CHECK_THAT(sim("dim = 1, t_end = 1, correction = { kind = 'shaw-reid', limiter = 'switch' }"),
             Contains("sim.lua:2: sph.simulation: option 'correction.limiter' must be one of 'shock', 'none', got 'switch'"));
  CHECK_THAT(sim("dim = 1, t_end = 1, correction = { kind = 'shaw-reid', limiter = 'shock', shock_xi = 0 }"),
             Contains("sim.lua:2: sph.simulation: option 'correction.shock_xi' must be > 0, got 0"));
  CHECK_THAT(sim("dim = 1, t_end = 1, correction = { kind = 'shaw-reid', shock_xi = -0.1 }"),
             Contains("sim.lua:2: sph.simulation: option 'correction.shock_xi' must be > 0, got -0.1"));
  CHECK_THAT(sim("dim = 1, t_end = 1, correction = { kind = 'shaw-reid', shock_ix = 0.1 }"),
             Contains("unknown option 'shock_ix' in 'correction' (did you mean 'shock_xi'?"));
  CHECK_THAT(sim("dim = 1, t_end = 1, continuity = 'density'"),
             Contains("option 'continuity' must be one of 'mass', 'volume', got 'density'"));
  CHECK_THAT(sim("dim = 1, t_end = 1, correction = 'shaw-reed'"), Contains("(did you mean 'shaw-reid'?)"));
  CHECK_THAT(sim("dim = 1, t_end = 1, correction = { lambda = 1 }"), Contains("missing required option 'correction.kind'"));
  CHECK_THAT(sim("dim = 1, t_end = 1, viscosity = 1"), Contains("option 'viscosity' must be false, true or a table { alpha = 1, beta = 1, eta = 0.1 }, got number"));
  CHECK_THAT(sim("dim = 1, t_end = 1, viscosity = { eta = -1 }"), Contains("option 'viscosity.eta' must be > 0"));
  CHECK_THAT(sim("dim = 1, t_end = 1, output = { every = 1, feilds = {} }"),
             Contains("unknown option 'feilds' in 'output' (did you mean 'fields'?"));
  CHECK_THAT(sim("dim = 1, t_end = 1, output = { fields = { 'rho', 3 } }"), Contains("element 2 is a number"));
  CHECK_THAT(sim("dim = 1, t_end = 1, name = 'a/b'"), Contains("names the output files"));
  CHECK_THAT(sim("dim = 1, t_end = 1, 7"), Contains("unexpected value without a name"));
  CHECK_THAT(failure(run_text("notable.lua", "sph.simulation('x')\n")), Contains("expects a table of options"));
}

TEST_CASE("valid option spellings are accepted", "[options]") {
  const auto o = run_text("good.lua", R"(
local sim = sph.simulation{ dim = 2, name = "g", kernel = "wendland-c2", hdx = 1.2, cfl = 0.25, dt = 1e-8,
  t_end = 1e-6, max_steps = 3, gravity = { 0, -9.81 }, viscosity = { alpha = 0.5, beta = 0, eta = 0.05 },
  correction = { kind = "shaw-reid", lambda = 0.5, form = "conservative" }, contact = "continuum",
  continuity = "volume",
  output = { every = 1e-7, fields = { "rho", "p" }, progress = false } }
local sim2 = sph.simulation{ dim = 3, t_end = 1, viscosity = false, correction = "shaw-reid" }
assert(sim.name == "g" and sim.dim == 2 and sim2.name == "good")
)");
  INFO(o.message);
  CHECK(o.ok);
}

TEST_CASE("material options are checked per EOS and strength kind", "[options]") {
  const auto mat = [](const std::string& options) {
    return failure(run_text("mat.lua", "sph.material{ name = 'm', rho0 = 1000, " + options + " }\n"));
  };
  CHECK_THAT(mat("eos = { kind = 'linear', K = -1 }"), Contains("mat.lua:1: sph.material: option 'eos.K' must be > 0"));
  CHECK_THAT(mat("eos = { kind = 'linear' }"), Contains("missing required option 'eos.K'"));
  CHECK_THAT(mat("eos = { kind = 'perfect-gas' }"),
             Contains("option 'eos.kind' must be one of 'linear', 'mie-grueneisen', 'tait', 'ideal-gas', got 'perfect-gas'"));
  CHECK_THAT(mat("eos = { kind = 'tait', c0 = 1500 }"), Contains("missing required option 'eos.gamma'"));
  CHECK_THAT(mat("eos = { kind = 'tait', c0 = 1500, gamma = 0.5 }"), Contains("option 'eos.gamma' must be >= 1, got 0.5"));
  CHECK_THAT(mat("eos = { kind = 'ideal-gas', gamma = 1 }"), Contains("option 'eos.gamma' must be > 1, got 1"));
  CHECK_THAT(mat("eos = { kind = 'mie-grueneisen', C = 5000, S = 1.5, gamma = 2 }"),
             Contains("option 'eos.gamma' applies to kinds 'tait', 'ideal-gas' only, this one is 'mie-grueneisen'"));
  CHECK_THAT(mat("eos = { kind = 'ideal-gas', gamma = 1.4 }, strength = { kind = 'elastic', mu = 1 }"),
             Contains("option 'strength' must be absent: a material with the ideal gas EOS has no strength"));
  CHECK_THAT(mat("eos = { kind = 'linear', K = 1 }, strength = { kind = 'johnson-cook', mu = 1, A = 1, B = 1 }"),
             Contains("missing required option 'strength.n'"));
  CHECK_THAT(mat("eos = { kind = 'linear', K = 1 }, strength = { kind = 'johnson-cook', mu = 1, A = 1, B = 1, n = 0.3, cv = 400 }"),
             Contains("option 'strength.T_melt' is required: thermal softening is on (cv > 0)"));
  CHECK_THAT(mat("eos = { kind = 'linear', K = 1 }, strength = { kind = 'johnson-cook', mu = 1, A = 1, B = 1, n = 0.3, "
                 "cv = 400, T_melt = 200 }"),
             Contains("option 'strength.T_melt' must exceed T_room (293), got 200"));
  CHECK_THAT(mat("eos = { kind = 'linear', K = 1 }, strength = { kind = 'von-mises', mu = 1, yield = 1, hardening = -1 }"),
             Contains("option 'strength.hardening' must be >= 0"));
  CHECK_THAT(mat("eos = { kind = 'linear', K = 1 }, strength = { kind = 'elastic', mu = 1, A = 1 }"),
             Contains("option 'strength.A' applies to kind 'johnson-cook' only, this one is 'elastic'"));
  CHECK_THAT(mat("eos = { kind = 'mie-grueneisen', C = 5000, S = 1.5, Gamma = 2, tension = 'square' }"),
             Contains("option 'eos.tension' must be one of 'linear', 'cubic'"));
  CHECK_THAT(mat("eos = { kind = 'mie-grueneisen', C = 5000, S = 1.5, Gamma = 2, K = 1 }"),
             Contains("option 'eos.K' applies to kind 'linear' only"));
  CHECK_THAT(mat("eos = { kind = 'linear', K = 1 }, strength = { kind = 'elastic', mu = -2 }"),
             Contains("option 'strength.mu' must be > 0, got -2"));
  CHECK_THAT(mat("eos = { kind = 'linear', K = 1 }, strength = { kind = 'von-mises', mu = 2 }"),
             Contains("missing required option 'strength.yield'"));
  CHECK_THAT(mat("eos = { kind = 'linear', K = 1 }, strength = { kind = 'elastic', mu = 2, yield = 1 }"),
             Contains("option 'strength.yield' applies to kind 'von-mises' only, this one is 'elastic'"));
  CHECK_THAT(mat("eos = 'linear'"), Contains("option 'eos' must be a table, got string"));
  CHECK_THAT(mat(""), Contains("missing required option 'eos'"));
  CHECK_THAT(failure(run_text("dup.lua", "local eos = { kind = 'linear', K = 1 }\n"
                                         "sph.material{ name = 'm', rho0 = 1, eos = eos }\n"
                                         "sph.material{ name = 'm', rho0 = 1, eos = eos }\n")),
             Contains("dup.lua:3: sph.material: option 'name' 'm' is already used by the material declared at"));
  const auto ok = run_text("mat_ok.lua", R"(
local m = sph.material{ name = "steel", rho0 = 7850,
  eos = { kind = "mie-grueneisen", C = 4570, S = 1.49, Gamma = 1.93, tension = "cubic" },
  strength = { kind = "von-mises", mu = 81.8e9, yield = 350e6, hardening = 1e9 } }
assert(m.name == "steel" and m.rho0 == 7850 and tostring(m) == "material 'steel'")
sph.material{ name = "water", rho0 = 1000, eos = { kind = "tait", c0 = 1480, gamma = 7 } }
sph.material{ name = "air", rho0 = 1.2, eos = { kind = "ideal-gas", gamma = 1.4 } }
sph.material{ name = "cu", rho0 = 8960, eos = { kind = "mie-grueneisen", C = 3940, S = 1.49, Gamma = 2.0 },
  strength = { kind = "johnson-cook", mu = 46e9, A = 90e6, B = 292e6, n = 0.31, C = 0.025, epsdot0 = 1,
               m = 1.09, T_room = 293, T_melt = 1356, cv = 383 } }
sph.material{ name = "cu_cold", rho0 = 8960, eos = { kind = "linear", K = 140e9 },
  strength = { kind = "johnson-cook", mu = 46e9, A = 90e6, B = 292e6, n = 0.31 } }
)");
  INFO(ok.message);
  CHECK(ok.ok);
}

TEST_CASE("shapes check their options and combine by + and -", "[geometry]") {
  const auto o = run_text("shapes.lua", R"(
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 2, max_steps = 1 }
local plate = sph.rectangle{ min = { 0, 0 }, max = { 0.01, 0.01 } }
local hole = sph.disc{ center = { 0.005, 0.005 }, radius = 0.002 }
local round = sph.predicate{ min = { 0.02, 0 }, max = { 0.03, 0.01 },
                             inside = function(x, y) return (x - 0.025)^2 + (y - 0.005)^2 < 0.005^2 end }
local a = sim:body{ name = "plate", material = al, shape = plate - hole, dx = 0.001 }
local b = sim:body{ name = "pair", material = al, shape = sph.union{ round, sph.ring{ center = { 0.05, 0 }, inner = 0.001, outer = 0.003 } },
                    dx = 0.001, velocity = function(x, y) return 1, -1 end }
local c = sim:body{ name = "both", material = al, shape = sph.difference(plate + hole, hole), dx = 0.001,
                    origin = { 0.0005, 0.0005 }, fixed = true }
assert(plate.dim == 2 and plate.kind == "rectangle")
local lo, hi = plate:bounds()
assert(lo[1] == 0 and hi[2] == 0.01)
assert(tostring(a) == "body 'plate'" and a.index == 1 and b.index == 2)
local d3 = sph.box{ min = { 0, 0, 0 }, max = { 1, 1, 1 } } + sph.sphere{ center = { 2, 0, 0 }, radius = 1 }
  - sph.cylinder{ base = { 0, 0, 0 }, axis = { 0, 0, 2 }, radius = 0.1, length = 1 }
assert(d3.dim == 3)
sph.segment{ from = 0, to = 1 }
)");
  INFO(o.message);
  CHECK(o.ok);

  const auto shape = [](const std::string& code) { return failure(run_text("shape.lua", code + "\n")); };
  CHECK_THAT(shape("sph.disc{ center = { 0, 0 }, radius = 0 }"), Contains("shape.lua:1: sph.disc: option 'radius' must be > 0"));
  CHECK_THAT(shape("sph.disc{ centre = { 0, 0 }, radius = 1 }"), Contains("missing required option 'center'"));
  CHECK_THAT(shape("sph.disc{ center = { 0, 0 }, radius = 1, centre = 1 }"),
             Contains("unknown option 'centre' (did you mean 'center'?"));
  CHECK_THAT(shape("sph.rectangle{ min = { 0, 1 }, max = { 1, 0 } }"), Contains("option 'max' must exceed 'min'"));
  CHECK_THAT(shape("sph.box{ min = { 0, 0 }, max = { 1, 1 } }"),  // a 3-D box needs z too
             Contains("option 'max' must exceed 'min' in every coordinate (coordinate 3: min 0 >= max 0)"));
  CHECK_THAT(shape("sph.ring{ center = { 0, 0 }, inner = 2, outer = 1 }"), Contains("option 'outer' must exceed 'inner'"));
  CHECK_THAT(shape("sph.segment{ from = 1, to = 0 }"), Contains("option 'to' must exceed 'from'"));
  CHECK_THAT(shape("sph.cylinder{ base = { 0 }, axis = { 0, 0, 0 }, radius = 1, length = 1 }"),
             Contains("option 'axis' must not be the zero vector"));
  CHECK_THAT(shape("local x = sph.disc{ center = { 0 }, radius = 1 } + sph.sphere{ center = { 0 }, radius = 1 }"),
             Contains("shape.lua:1: shape + shape: cannot combine a 2-D disc with a 3-D sphere"));
  CHECK_THAT(shape("sph.union{ sph.disc{ center = { 0 }, radius = 1 }, 3 }"),
             Contains("sph.union: element 2 must be a shape"));
  CHECK_THAT(shape("sph.difference(sph.disc{ center = { 0 }, radius = 1 })"), Contains("expects two shapes"));
  CHECK_THAT(shape("sph.predicate{ min = { 0 }, max = { 1, 1 }, inside = function() return true end }"),
             Contains("option 'max' has 2 components but 'min' has 1"));
  CHECK_THAT(shape("sph.predicate{ min = { 0 }, max = { 1 }, inside = true }"),
             Contains("option 'inside' must be a function"));
}

TEST_CASE("body options are checked", "[geometry]") {
  const std::string head = R"(local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, max_steps = 1 }
local seg = sph.segment{ from = 0, to = 0.01 }
)";
  const auto body = [&](const std::string& code) { return failure(run_text("body.lua", head + code + "\n")); };
  CHECK_THAT(body("sim:body{ name = 'b', material = al, shape = seg, dx = -1 }"),
             Contains("body.lua:4: sim:body: option 'dx' must be > 0, got -1"));
  CHECK_THAT(body("sim:body{ name = 'b', material = seg, shape = seg, dx = 1e-3 }"),
             Contains("option 'material' must be a material from sph.material, got shape"));
  CHECK_THAT(body("sim:body{ name = 'b', material = al, dx = 1e-3 }"), Contains("missing required option 'shape'"));
  CHECK_THAT(body("sim:body{ name = 'b', material = al, shape = sph.disc{ center = { 0 }, radius = 1 }, dx = 1e-3 }"),
             Contains("option 'shape' is a 2-D disc, but the simulation has dim = 1"));
  CHECK_THAT(body("sim:body{ name = 'b', material = al, shape = seg, dx = 1e-3, velocity = { 1, 2 } }"),
             Contains("option 'velocity' must be an array of 1 number, got 2 values"));
  CHECK_THAT(body("sim:body{ name = 'b', material = al, shape = seg, dx = 1e-3, velocity = function() end }"),
             Contains("option 'velocity' function returned nothing"));
  CHECK_THAT(body("sim:body{ name = 'b', material = al, shape = seg, dx = 1e-3, velocity = function() return 1, 2 end }"),
             Contains("non-zero component 2 in a 1-D simulation"));
  CHECK_THAT(body("sim:body{ name = 'b', material = al, shape = seg, dx = 1e-3, fixd = true }"),
             Contains("unknown option 'fixd' (did you mean 'fixed'?"));
  const auto dup = body("sim:body{ name = 'b', material = al, shape = seg, dx = 1e-3 }\n"
                        "sim:body{ name = 'b', material = al, shape = seg, dx = 1e-3 }");
  CHECK_THAT(dup, Contains("body.lua:5: sim:body: option 'name' 'b' is already used by the body added at "));
  CHECK_THAT(dup, Contains("body.lua:4"));
  CHECK_THAT(body("sim.body{ name = 'b' }"), Contains("self must be a simulation (write sim:body{...}, with a colon)"));
  CHECK_THAT(body("sim:bdy{ name = 'b' }"), Contains("simulation has no field or method 'bdy' (did you mean 'body'?"));
  CHECK_THAT(body("sim:run()"), Contains("the simulation has no bodies"));

  const auto predicate = failure(run_text("pred.lua", head + R"(
local bad = sph.predicate{ min = { 0 }, max = { 1 }, inside = function(x)
  return x < nil
end }
sim:body{ name = "b", material = al, shape = bad, dx = 0.1 }
)"),
                                 ErrorKind::Script);
  CHECK_THAT(predicate, Contains("pred.lua:6: attempt to compare"));
  CHECK_THAT(predicate, Contains("stack traceback"));
  CHECK_THAT(failure(run_text("pred_nil.lua", head + R"(
local bad = sph.predicate{ min = { 0 }, max = { 1 }, inside = function(x) end }
sim:body{ name = "b", material = al, shape = bad, dx = 0.1 }
)"),
                     ErrorKind::Script),
             Contains("'inside' must return true or false, got nil"));
}

TEST_CASE("unknown sph functions get a suggestion; Lua errors keep Lua's message", "[run]") {
  CHECK_THAT(failure(run_text("fn.lua", "sph.simulaton{ dim = 1 }\n")),
             Contains("fn.lua:1: sph: no function or field 'sph.simulaton' (did you mean 'simulation'?"));
  const auto msg = failure(run_text("rt.lua", "local t = nil\nprint(t.x)\n"), ErrorKind::Script);
  CHECK_THAT(msg, Contains("rt.lua:2: attempt to index a nil value"));
  CHECK_THAT(msg, Contains("stack traceback"));
  CHECK_THAT(failure(run_text("syntax.lua", "local = 1\n"), ErrorKind::Syntax), Contains("syntax.lua:1:"));
}

TEST_CASE("optional effects switch on by true or a settings table", "[options]") {
  const auto sim = [](const std::string& options) {
    return failure(run_text("fx.lua", "\nsph.simulation{ dim = 2, t_end = 1, " + options + " }\n"));
  };
  CHECK_THAT(sim("xsph = { eps = 2 }"), Contains("fx.lua:2: sph.simulation: option 'xsph.eps' must be in [0, 1], got 2"));
  CHECK_THAT(sim("xsph = 'on'"), Contains("option 'xsph' must be false, true or a table { eps = 0.5 }, got string"));
  CHECK_THAT(sim("artificial_stress = { esp = 0.3 }"),
             Contains("unknown option 'esp' in 'artificial_stress' (did you mean 'eps'? known: eps, n)"));
  CHECK_THAT(sim("artificial_stress = { n = 0 }"), Contains("option 'artificial_stress.n' must be > 0"));
  const auto ok = run_text("fx_ok.lua", R"(
sph.simulation{ dim = 2, t_end = 1, xsph = true, artificial_stress = { eps = 0.2, n = 4 }, viscosity = true }
sph.simulation{ dim = 2, t_end = 1, xsph = { eps = 0.3 }, artificial_stress = false }
)");
  INFO(ok.message);
  CHECK(ok.ok);
}

TEST_CASE("engine refusals are reported at the call that set the option", "[run]") {
  // Artificial stress needs strength: the engine refuses it, at the sph.simulation line.
  const auto msg = failure(run_text("art.lua", R"(local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, max_steps = 1,
  artificial_stress = true }
sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.001 }
sim:run()
)"));
  CHECK_THAT(msg, Contains("art.lua:2: option 'artificial_stress':"));
}

TEST_CASE("plane stress and the gradient correction are checked", "[options]") {
  const auto sim = [](const std::string& options) {
    return failure(run_text("sim.lua", "\nsph.simulation{ " + options + " }\n"));
  };
  CHECK_THAT(sim("dim = 3, t_end = 1, planar = 'plane-stress'"),
             Contains("sim.lua:2: sph.simulation: option 'planar' applies to dim = 2 only"));
  CHECK_THAT(sim("dim = 2, t_end = 1, planar = 'stress'"),
             Contains("option 'planar' must be one of 'plane-strain', 'plane-stress', got 'stress'"));
  CHECK_THAT(sim("dim = 2, t_end = 1, gradient_correction = 'yes'"), Contains("option 'gradient_correction'"));
  // both need strength: the engine refuses them at the sph.simulation line
  for (const char* option : {"gradient_correction = true", "planar = 'plane-stress'"}) {
    const auto msg = failure(run_text("gc.lua", std::string(R"(local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 2, max_steps = 1,
  )") + option + R"( }
sim:body{ name = "b", material = al, shape = sph.rectangle{ min = { 0, 0 }, max = { 0.01, 0.01 } }, dx = 0.001 }
sim:run()
)"));
    INFO(option);
    CHECK_THAT(msg, Contains("gc.lua:2: option '"));
    CHECK_THAT(msg, Contains("strength"));
  }
}

TEST_CASE("planes are checked and reach the engine", "[geometry]") {
  const std::string head = R"(local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 2, max_steps = 1 }
)";
  const auto plane = [&](const std::string& code) { return failure(run_text("plane.lua", head + code + "\n")); };
  CHECK_THAT(plane("sim:plane{ name = 'floor', point = { 0, 0 }, normal = { 0, 0 } }"),
             Contains("plane.lua:3: sim:plane: option 'normal' must not be the zero vector"));
  CHECK_THAT(plane("sim:plane{ name = 'floor', point = { 0, 0 }, normal = { 0, 1, 0 } }"),
             Contains("option 'normal' must be an array of 1 to 2 numbers, got 3 values"));
  CHECK_THAT(plane("sim:plane{ name = 'floor', point = { 0, 0 }, normal = { 0, 1 }, kind = 'sticky' }"),
             Contains("option 'kind' must be one of 'wall', 'bonded', 'symmetry', 'free-slip', 'no-slip', got 'sticky'"));
  CHECK_THAT(plane("sim:plane{ name = 'floor', point = { 0, 0 }, normal = { 0, 1 }, kind = 'symmetry', slip = 'no-slip' }"),
             Contains("sim:plane: option 'slip' must be free-slip on a symmetry plane"));
  CHECK_THAT(plane("sim:plane{ name = 'floor', point = { 0, 0 }, normal = { 0, 1 }, kind = 'symmetry', friction = 0.2 }"),
             Contains("sim:plane: option 'friction' must be 0 on a symmetry plane"));
  CHECK_THAT(plane("sim:plane{ name = 'floor', point = { 0, 0 }, normal = { 0, 1 }, kind = 'no-slip', slip = 'free-slip' }"),
             Contains("sim:plane: option 'slip' cannot be given with kind = \"free-slip\" or \"no-slip\" (the old spelling"));
  CHECK_THAT(plane("sim:plane{ name = 'floor', point = { 0, 0 }, normal = { 0, 1 }, slip = 'sticky' }"),
             Contains("option 'slip' must be one of 'free-slip', 'no-slip', got 'sticky'"));
  CHECK_THAT(plane("sim:plane{ name = 'floor', normal = { 0, 1 } }"), Contains("missing required option 'point'"));
  CHECK_THAT(plane("sim:plane{ name = 'floor', point = { 0, 0 }, normal = { 0, 1 }, friction = -0.1 }"),
             Contains("plane.lua:3: sim:plane: option 'friction' must be >= 0"));
  CHECK_THAT(plane("sim:plane{ name = 'floor', point = { 0, 0 }, normal = { 0, 1 }, kind = 'no-slip', friction = 0.3 }"),
             Contains("option 'friction' applies to a free-slip wall"));
  const auto ok = run_text("plane_ok.lua", head + R"(
sim:plane{ name = "floor", point = { 0, 0 }, normal = { 0, 1 }, kind = "no-slip" }
sim:plane{ name = "left", point = { 0 }, normal = { 1 } }
sim:plane{ name = "right", point = { 0.01 }, normal = { -1 }, kind = "bonded", slip = "no-slip" }
sim:plane{ name = "top", point = { 0, 0.01 }, normal = { 0, -1 }, kind = "symmetry" }
sim:body{ name = "block", material = al, shape = sph.rectangle{ min = { 0, 0 }, max = { 0.01, 0.01 } }, dx = 0.001 }
sim:run()
)");
  INFO(ok.message);
  CHECK(ok.ok);
  // no kind: a compression-only wall; the old spelling is a bonded plane
  // with that slip; --dry-run names each plane's kind
  const auto dry = run_text("plane_dry.lua", head + R"(
sim:plane{ name = "floor", point = { 0, 0 }, normal = { 0, 1 }, slip = "no-slip" }
sim:plane{ name = "left", point = { 0 }, normal = { 1 }, kind = "free-slip" }
sim:plane{ name = "right", point = { 0.01 }, normal = { -1 }, kind = "no-slip" }
sim:plane{ name = "top", point = { 0, 0.01 }, normal = { 0, -1 }, kind = "symmetry" }
sim:body{ name = "block", material = al, shape = sph.rectangle{ min = { 0, 0 }, max = { 0.01, 0.01 } }, dx = 0.001 }
sim:run()
)", [] { test::DeckOptions o; o.dry_run = true; return o; }());
  INFO(dry.message);
  CHECK_THAT(dry.out, Contains("plane 'floor': wall (compression-only: pushes, never pulls), no-slip"));
  CHECK_THAT(dry.out, Contains("plane 'left': bonded (holds tension), free-slip"));
  CHECK_THAT(dry.out, Contains("plane 'right': bonded (holds tension), no-slip"));
  CHECK_THAT(dry.out, Contains("plane 'top': symmetry (the body's mirror image is its other half), free-slip"));
  CHECK_THAT(dry.out, Contains("compression-only walls"));
}

TEST_CASE("the step view gives each plane's force on each body", "[hooks][planes]") {
  // A block falls onto the floor at 10 m/s: the floor pushes it up while in
  // contact, the ceiling far above never touches it; s:wall_force with a
  // body and without one agree (one body), and a plane's series is written.
  const auto r = run_text("wall_force.lua", R"(
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 2, max_steps = 15, viscosity = false }
local b = sim:body{ name = "block", material = al, dx = 0.001, velocity = { 0, -10 },
  shape = sph.rectangle{ min = { 0, 0 }, max = { 0.01, 0.005 } } }
sim:plane{ name = "floor", point = { 0, 0 }, normal = { 0, 1 } }
sim:plane{ name = "ceiling", point = { 0, 1 }, normal = { 0, -1 } }
local up, touching = 0, true
sim:on_step{ every = 1, function(s)
  local f = s:wall_force("floor", b)
  assert(f[2] == s:wall_force("floor")[2] and f[1] == s:wall_force("floor", "block")[1])
  assert(s:wall_force("ceiling")[2] == 0 and not s:wall_contact("ceiling", b))
  assert(s:wall_heat("floor") == 0)
  if s.step > 0 then up = math.min(up == 0 and math.huge or up, f[2]); touching = touching and s:wall_contact("floor", b) end
end }
sim:run()
local t, f = sim:series("wall_force.floor")
assert(#t == 16, "one value per step and the start: " .. #t)
sim:report("smallest_push", up)
sim:report("touching", touching and 1 or 0)
)");
  INFO(r.message);
  REQUIRE(r.ok);
  CHECK(r.record.metrics.at("smallest_push") > 0);
  CHECK(r.record.metrics.at("touching") == 1);
  const auto bad = run_text("wall_force_bad.lua", R"(
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 2, max_steps = 1 }
sim:body{ name = "block", material = al, dx = 0.001, shape = sph.rectangle{ min = { 0, 0 }, max = { 0.01, 0.005 } } }
sim:plane{ name = "floor", point = { 0, 0 }, normal = { 0, 1 } }
sim:on_step{ every = 1, function(s) s:wall_force("flor") end }
sim:run()
)");
  CHECK_FALSE(bad.ok);
  CHECK_THAT(bad.message, Contains("unknown plane 'flor'") && Contains("floor"));
  const auto taken = run_text("wall_series.lua", R"(
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 2, max_steps = 1 }
sim:body{ name = "block", material = al, dx = 0.001, shape = sph.rectangle{ min = { 0, 0 }, max = { 0.01, 0.005 } } }
sim:plane{ name = "floor", point = { 0, 0 }, normal = { 0, 1 } }
sim:on_step{ every = 1, function(s) s:record("wall_force.floor", 1) end }
sim:run()
)");
  CHECK_FALSE(taken.ok);
  CHECK_THAT(taken.message, Contains("names starting with 'wall_force.' are the engine's own"));
}

TEST_CASE("checkpoint and guard options are checked", "[options][checkpoint]") {
  const auto ck = [](const std::string& options) {
    return failure(run_text("ck.lua", std::string(bar_1d) + "sim:checkpoint{ " + options + " }\n"));
  };
  CHECK_THAT(ck("evry = 1e-6"), Contains("ck.lua:5: sim:checkpoint: unknown option 'evry' (did you mean 'every'?"));
  CHECK_THAT(ck("keep = 2"), Contains("needs 'every' (simulated time between checkpoints) or 'every_wall'"));
  CHECK_THAT(ck("every = -1"), Contains("option 'every' must be > 0"));
  CHECK_THAT(ck("every = 1, keep = 0"), Contains("option 'keep' must be in [1, 1000000], got 0"));
  CHECK_THAT(ck("every = 1, save = 3"), Contains("option 'save' must be a function, got number"));
  CHECK_THAT(ck("every = 1, save = function() end"), Contains("option 'save' needs 'restore'"));
  CHECK_THAT(ck("every = 1, restore = function() end"), Contains("option 'restore' needs 'save'"));
  CHECK_THAT(failure(run_text("ck2.lua", std::string(bar_1d) + "sim:checkpoint{ every = 1 }\nsim:checkpoint{ every = 2 }\n")),
             Contains("ck2.lua:6: sim:checkpoint: was already called for this simulation (at ") && Contains("ck2.lua:5)"));
  // save() must return plain values
  test::DeckOptions out;
  out.out_dir = (std::filesystem::temp_directory_path() / ("sphlua_ck3_" + std::to_string(::getpid()))).string();
  CHECK_THAT(failure(run_text("ck3.lua", std::string(bar_1d) +
                                         "sim:checkpoint{ every = 1e-9, save = function() return { f = print } end, restore = function() end }\nsim:run()\n", out),
                     ErrorKind::Script),
             Contains("save().f is a function: only nil, booleans, numbers, strings and tables of them can be checkpointed"));

  const auto sim = [](const std::string& options) {
    return failure(run_text("g.lua", "\nsph.simulation{ dim = 2, t_end = 1, " + options + " }\n"));
  };
  CHECK_THAT(sim("domain = { min = { 0, 0 } }"), Contains("option 'domain' needs both 'min' and 'max'"));
  CHECK_THAT(sim("domain = { min = { 0, 0 }, max = { 1, 0 } }"), Contains("option 'domain' needs min < max in every component (component 2"));
  CHECK_THAT(sim("domain = { min = { 0, 0 }, max = { 1, 1 }, mx = 1 }"), Contains("unknown option 'mx' in 'domain'"));
  CHECK_THAT(sim("max_speed = 0"), Contains("option 'max_speed' must be > 0, got 0"));
  CHECK_THAT(sim("dt_collapse = 1"), Contains("option 'dt_collapse' must be in (0, 1), got 1"));
  std::filesystem::remove_all(out.out_dir);
}

TEST_CASE("sph.convergence runs the problem at n, 2n, 4n and reports each level and the observed orders", "[convergence]") {
  // errors falling as 1/n^2 and 1/n: orders 2 and 1 exactly (n a power of two)
  const auto o = run_text("conv.lua", std::string(bar_1d) + R"(
local names = {}
local finest = sph.convergence{ n = 8, levels = 3, name = "p", orders = { "e2", "e1" },
  solve = function(n, name)
    names[#names + 1] = name
    return sim, { e2 = 1 / n^2, e1 = -1 / n, n = n }
  end }
sim:report("names", #names)
assert(names[1] == "p" and names[2] == "p_n16" and names[3] == "p_n32", table.concat(names, ","))
assert(finest.n == 32)
)");
  REQUIRE(o.ok);
  const auto& m = o.record.metrics;
  CHECK(m.at("names") == 3);
  CHECK(m.at("e2") == 1.0 / 64);
  CHECK(m.at("e2_n16") == 1.0 / 256);
  CHECK(m.at("e1_n32") == -1.0 / 32);
  CHECK(m.at("n_n32") == 32);
  CHECK(m.at("order_e2_n16") == 2);
  CHECK(m.at("order_e2_n32") == 2);
  CHECK(m.at("order_e2") == 2);
  CHECK(m.at("order_e1") == 1);
  CHECK(m.count("order_n") == 0);  // only the metrics named in orders
  // one level: the problem once, its metrics without a suffix, no orders
  const auto one = run_text("conv1.lua", std::string(bar_1d) +
                                             "sph.convergence{ n = 10, name = 'p', solve = function(n) return sim, { e = n } end }\n");
  REQUIRE(one.ok);
  CHECK(one.record.metrics.at("e") == 10);
  CHECK(one.record.metrics.count("order_e") == 0);
  // bad options name the deck's line
  const auto bad = [](const std::string& options) {
    return failure(run_text("cb.lua", std::string(bar_1d) + "sph.convergence{ " + options + " }\n"), ErrorKind::Script);
  };
  const std::string solve = "name = 'p', solve = function(n) return sim, { e = 1 / n } end";
  CHECK_THAT(bad("n = 10, levels = 0, " + solve), Contains("cb.lua:5: sph.convergence: option 'levels' must be a whole number >= 1, got 0"));
  CHECK_THAT(bad("n = 2.5, " + solve), Contains("cb.lua:5: sph.convergence: option 'n' must be a whole number >= 1"));
  CHECK_THAT(bad("n = 10, levls = 2, " + solve), Contains("cb.lua:5: sph.convergence: unknown option 'levls'"));
  CHECK_THAT(bad("n = 10, levels = 2, orders = { 'e', 'l1' }, " + solve),
             Contains("cb.lua:5: sph.convergence: option 'orders': solve() returned no number 'l1' at n = 20"));
  CHECK_THAT(bad("n = 10, name = 'p', solve = function(n) return sim end"),
             Contains("cb.lua:5: sph.convergence: solve(10, ...) must return the simulation and a table of metrics"));
}
