// sim:body{ rho, e, p, T }: the initial state per body and per particle,
// derived through the EOS, and the combinations refused at the deck's line.
#include <catch2/catch.hpp>

#include <cmath>

#include "support.hpp"

using Catch::Matchers::Contains;
using sphlua::lua::ErrorKind;
using test::run_text;

namespace {

// Line 1: materials; line 2: the simulation; line 3: the body with `opts`;
// then a check at step 0 of every particle against `check(x, rho, e, p, m)`,
// which returns an error text or nil.
std::string deck(const std::string& material, const std::string& opts, const std::string& check,
                 int dim = 1) {
  const std::string shape = dim == 1 ? "sph.segment{ from = 0, to = 0.01 }"
                                     : "sph.rectangle{ min = { 0, 0 }, max = { 0.01, 0.006 } }";
  return "local m = " + material + "\n" + "local sim = sph.simulation{ dim = " + std::to_string(dim) +
         ", max_steps = 1, viscosity = false }\n" + "local b = sim:body{ name = 'b', material = m, dx = 0.001, shape = " +
         shape + ", " + opts + " }\n" + R"(
local checked = 0
sim:on_step{ every = 1, function(s)
  if s.step > 0 then return end
  local x, rho, e, p, mass = s:values("x"), s:values("rho"), s:values("e"), s:values("p"), s:values("m")
  local check = )" + check + R"(
  for i = 1, #x do
    local err = check(x[i], rho[i], e[i], p[i], mass[i])
    if err then error(string.format("particle %d at x = %g: %s", i, x[i], err)) end
  end
  checked = #x
end }
sim:run()
sim:report("checked", checked)
)";
}

const char* gas = "sph.material{ name = 'gas', rho0 = 1, eos = { kind = 'ideal-gas', gamma = 1.4 } }";
const char* water = "sph.material{ name = 'water', rho0 = 1000, eos = { kind = 'tait', c0 = 50, gamma = 7 } }";
const char* al_linear = "sph.material{ name = 'al', rho0 = 2700, eos = { kind = 'linear', K = 70e9 } }";
const char* copper_mg =
    "sph.material{ name = 'cu', rho0 = 8930, eos = { kind = 'mie-grueneisen', C = 3940, S = 1.49, Gamma = 2.0 } }";
const char* copper_jc =
    "sph.material{ name = 'cu', rho0 = 8930, eos = { kind = 'mie-grueneisen', C = 3940, S = 1.49, Gamma = 2.0 },"
    " strength = { kind = 'johnson-cook', mu = 46e9, A = 90e6, B = 292e6, n = 0.31, cv = 383, T_room = 293, T_melt = 1356 } }";

void runs(const std::string& name, const std::string& text) {
  const auto o = run_text(name, text);
  INFO(o.message);
  REQUIRE(o.ok);
  CHECK(o.record.metrics.at("checked") == 10.0);
}

}  // namespace

TEST_CASE("an ideal gas from p or e: p = (gamma - 1) rho e, mass = rho dx", "[initial_state]") {
  runs("gas_p.lua", deck(gas, "rho = 0.125, p = 0.1",
                         "function(x, rho, e, p, m) if math.abs(rho - 0.125) > 0 then return 'rho' end "
                         "if math.abs(p / 0.1 - 1) > 1e-14 then return 'p = ' .. p end "
                         "if math.abs(e / (0.1 / (0.4 * 0.125)) - 1) > 1e-14 then return 'e' end "
                         "if math.abs(m / (0.125 * 0.001) - 1) > 1e-14 then return 'm' end end"));
  runs("gas_e.lua", deck(gas, "e = 2.5",
                         "function(x, rho, e, p, m) if rho ~= 1 or e ~= 2.5 then return 'state' end "
                         "if math.abs(p - 1) > 1e-14 then return 'p = ' .. p end end"));
  // per particle: a stratified column, p given as a function of position
  runs("gas_fn.lua", deck(gas, "rho = function(x) return 1 + 10 * x end, p = function(x) return 2 - x end",
                          "function(x, rho, e, p, m) if math.abs(rho - (1 + 10 * x)) > 1e-14 then return 'rho' end "
                          "if math.abs(p - (2 - x)) > 1e-13 then return 'p = ' .. p end "
                          "if math.abs(m - rho * 0.001) > 1e-17 then return 'm' end end"));
}

TEST_CASE("condensed materials: p sets rho (linear, Tait) or e (Mie-Grueneisen); T sets e (Johnson-Cook)",
          "[initial_state]") {
  // linear: rho = rho0 (1 + p / K)
  runs("linear_p.lua", deck(al_linear, "p = 7e8",
                            "function(x, rho, e, p, m) if math.abs(rho / 2727 - 1) > 1e-14 then return 'rho = ' .. rho end "
                            "if math.abs(p / 7e8 - 1) > 1e-12 then return 'p = ' .. p end "
                            "if math.abs(m / (2727 * 0.001) - 1) > 1e-14 then return 'm' end end"));
  runs("mg_p.lua", deck(copper_mg, "p = 1e9, rho = 8930",
                        "function(x, rho, e, p, m) if math.abs(e / (1e9 / (2 * 8930)) - 1) > 1e-12 then return 'e = ' .. e end "
                        "if math.abs(p / 1e9 - 1) > 1e-12 then return 'p = ' .. p end end"));
  runs("jc_T.lua", deck(copper_jc, "T = 600",
                        "function(x, rho, e, p, m) if math.abs(e / (383 * 307) - 1) > 1e-14 then return 'e = ' .. e end end"));
}

TEST_CASE("a Tait column given by p(y) gets the density that gives that pressure", "[initial_state]") {
  // Tait: rho = rho0 (1 + p / B)^(1/gamma), B = rho0 c0^2 / gamma
  const auto p = run_text("column_p.lua", R"(
local m = )" + std::string(water) + R"(
local sim = sph.simulation{ dim = 2, max_steps = 1, viscosity = false }
sim:body{ name = 'b', material = m, dx = 0.001, shape = sph.rectangle{ min = { 0, 0 }, max = { 0.01, 0.006 } },
  p = function(x, y) return 1000 * 9.81 * (0.006 - y) end }
local worst = 0
sim:on_step{ every = 1, function(s)
  if s.step > 0 then return end
  local y, p = s:values("y"), s:values("p")
  for i = 1, #y do worst = math.max(worst, math.abs(p[i] - 1000 * 9.81 * (0.006 - y[i]))) end
end }
sim:run()
sim:report("worst", worst)
)");
  INFO(p.message);
  REQUIRE(p.ok);
  CHECK(p.record.metrics.at("worst") < 1e-9);  // Pa, against p up to 54 Pa: the EOS inverted to round-off
}

TEST_CASE("contradictory or impossible initial states are refused at the sim:body line", "[initial_state]") {
  const std::string ok_check = "function() return nil end";
  CHECK_THAT(failure(run_text("ep.lua", deck(gas, "e = 1, p = 1", ok_check))),
             Contains("ep.lua:3: sim:body: option 'p': give one of e, p and T, not e and p: each fixes the internal energy"));
  CHECK_THAT(failure(run_text("pt.lua", deck(copper_jc, "p = 1e9, T = 400", ok_check))),
             Contains("pt.lua:3: sim:body: option 'p': give one of e, p and T, not p and T"));
  CHECK_THAT(failure(run_text("gasT.lua", deck(gas, "T = 400", ok_check))),
             Contains("gasT.lua:3: sim:body: option 'T': material 'gas' (ideal gas EOS): T needs a material that defines "
                      "a temperature, Johnson-Cook strength with cv > 0 (T = T_room + e / cv); give e or p instead"));
  CHECK_THAT(failure(run_text("rp.lua", deck(al_linear, "rho = 2700, p = 1e8", ok_check))),
             Contains("rp.lua:3: sim:body: option 'p': material 'al' (linear EOS): the pressure depends on the "
                      "density alone, so p sets rho: give rho or p, not both"));
  CHECK_THAT(failure(run_text("mg0.lua", deck("sph.material{ name = 'x', rho0 = 8930, eos = { kind = 'mie-grueneisen', "
                                              "C = 3940, S = 1.49, Gamma = 0 } }",
                                              "p = 1e9", ok_check))),
             Contains("mg0.lua:3: sim:body: option 'p': material 'x' (Mie-Grueneisen EOS): with these parameters the "
                      "pressure does not depend on e (C 3940, S 1.49, Gamma 0"));
  CHECK_THAT(failure(run_text("neg.lua", deck(gas, "rho = -1, e = 1", ok_check))),
             Contains("neg.lua:3: sim:body: option 'rho': body 'b': rho must be > 0, got -1"));
  CHECK_THAT(failure(run_text("nege.lua", deck(gas, "e = -0.5", ok_check))),
             Contains("nege.lua:3: sim:body: option 'e': body 'b': e must be >= 0, got -0.5"));
  CHECK_THAT(failure(run_text("negp.lua", deck(gas, "p = -0.5", ok_check))),
             Contains("negp.lua:3: sim:body: option 'p': body 'b': a gas has p >= 0, got -0.5"));
  // per particle: the message names the position
  CHECK_THAT(failure(run_text("fn.lua", deck(gas, "rho = function(x) return x < 0.001 and -1 or 1 end, e = 1", ok_check))),
             Contains("fn.lua:3: sim:body: option 'rho': body 'b' at (0.0005, 0, 0): rho must be > 0, got -1"));
  CHECK_THAT(failure(run_text("far.lua", deck(al_linear, "rho = 6000", ok_check))),
             Contains("far.lua:3: sim:body: option 'rho': body 'b': rho = 6000 is more than a factor 2 from rho0 = 2700: "
                      "a condensed material starts near its reference density"));
  CHECK_THAT(failure(run_text("farp.lua", deck(al_linear, "p = -6e10", ok_check))),
             Contains("option 'p': body 'b': rho = 385.714 (from p = -6e+10) is more than a factor 2 from rho0"));
  CHECK_THAT(failure(run_text("cold.lua", deck(copper_mg, "rho = 9500, p = 1e8", ok_check))),
             Contains("cold.lua:3: sim:body: option 'p': body 'b': p = 1e+08 is below the cold pressure"));
  CHECK_THAT(failure(run_text("troom.lua", deck(copper_jc, "T = 200", ok_check))),
             Contains("troom.lua:3: sim:body: option 'T': body 'b': T = 200 is below T_room = 293"));
  CHECK_THAT(failure(run_text("type.lua", deck(gas, "e = 'hot'", ok_check))),
             Contains("type.lua:3: sim:body: option 'e' must be a number or a function(x, y, z) returning one, got string"));
  CHECK_THAT(failure(run_text("ret.lua", deck(gas, "e = function() return 'hot' end", ok_check))),
             Contains("ret.lua:3: sim:body: option 'e' function returned string at (0.0005, 0, 0); it must return a number"));
}
