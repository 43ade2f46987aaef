// The names a deck gets wrong, and what the message offers instead: the
// step view's members (fields apart from methods), field names in s:max and
// output.fields (the scene's own list, once each, with a did-you-mean), and
// the did-you-mean itself (synonyms, abbreviations).
#include <catch2/catch.hpp>

#include "suggest.hpp"
#include "support.hpp"

using Catch::Matchers::Contains;
using sphlua::lua::ErrorKind;
using test::bar_1d;
using test::run_text;

namespace {

// How often `word` appears in `text` as a whole name ("a, b, c", "'b'").
int listed(const std::string& text, const std::string& word) {
  int n = 0;
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    const char before = at ? text[at - 1] : ' ';
    const char after = at + word.size() < text.size() ? text[at + word.size()] : ' ';
    const auto part = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    if (!part(before) && !part(after)) ++n;
  }
  return n;
}

// A 2-D plastic plate: strength, so von_mises and the stress deviator exist.
std::string plate(const std::string& output) {
  return R"(local steel = sph.material{ name = "steel", rho0 = 7850, eos = { kind = "linear", K = 160e9 },
  strength = { kind = "von-mises", mu = 80e9, yield = 1e9 } }
local sim = sph.simulation{ dim = 2, max_steps = 2)" +
         output + R"( }
local plate = sim:body{ name = "plate", material = steel, dx = 1e-3,
  shape = sph.rectangle{ min = { 0, 0 }, max = { 4e-3, 4e-3 } } }
)";
}

}  // namespace

TEST_CASE("did-you-mean: synonyms and abbreviations where edit distance misses", "[names]") {
  using sphlua::lua::closest;
  const std::vector<std::string> view = {"dt", "step", "time", "max", "kinetic_energy", "total_energy"};
  CHECK(closest("t", view) == "time");  // one edit from "dt", but meant "time"
  CHECK(closest("timestep", view) == "dt");
  CHECK(closest("kin", view) == "kinetic_energy");  // the one name it begins
  CHECK_FALSE(closest("tim", {"time_a", "time_b"}));  // too far for a typo, and the beginning of two names
  CHECK(closest("plastic_strain", {"eps_p", "rho"}) == "eps_p");
  CHECK(closest("mxa", view) == "max");  // typos as before
  CHECK(sphlua::lua::suggestion_in_groups("t", {{"fields", {"time", "dt"}}, {"methods", {"max"}}, {"none", {}}}) ==
        "(did you mean 'time'? fields: dt, time; methods: max)");
}

TEST_CASE("the step view's unknown member: s.t suggests s.time and says which names are fields", "[names]") {
  const auto msg = failure(run_text("view_t.lua", std::string(bar_1d) + R"(
sim:on_step{ function(s) return s.t end }
sim:run()
)"),
                           ErrorKind::Script);
  CHECK_THAT(msg, Contains("view_t.lua:6: step view has no field or method 't' (did you mean 'time'? "
                           "fields: dt, step, time; methods: contact_force, count, "));
  CHECK_THAT(msg, Contains("record, stop, sum, total_energy, values, wall_contact, wall_force, wall_heat)"));
  CHECK(listed(msg, "time") == 2);  // the suggestion and its place among the fields, not among the methods
}

TEST_CASE("s:max of an unknown field lists the scalars the scene has, derived ones included, once each", "[names]") {
  const auto msg = failure(run_text("max_field.lua", plate("") + R"(
sim:on_step{ function(s) return s:max("plastic_strain") end }
sim:run()
)"),
                           ErrorKind::Script);
  CHECK_THAT(msg, Contains("s:max: unknown field 'plastic_strain' (did you mean 'eps_p'? this scene has: "));
  for (const char* name : {"eps_p", "von_mises", "speed", "sigma_xx", "sigma_xy", "vx", "vy", "s_xy", "rho", "p"}) {
    INFO(name);
    CHECK(listed(msg, name) == (std::string(name) == "eps_p" ? 2 : 1));
  }
  CHECK(listed(msg, "v") == 0);  // a vector is not a scalar: s:max cannot take it
  CHECK(listed(msg, "S") == 0);

  const auto typo = failure(run_text("max_typo.lua", plate("") + R"(
sim:on_step{ function(s) return s:max("vonmises") end }
sim:run()
)"),
                            ErrorKind::Script);
  CHECK_THAT(typo, Contains("unknown field 'vonmises' (did you mean 'von_mises'?"));

  const auto vector = failure(run_text("max_vector.lua", plate("") + R"(
sim:on_step{ function(s) return s:max("v") end }
sim:run()
)"),
                              ErrorKind::Script);
  CHECK_THAT(vector, Contains("s:max: field 'v' is not a scalar: take one of its components (vx, vy)"));
}

TEST_CASE("output.fields: an unknown name gets a did-you-mean and the scene's names once each", "[names]") {
  const auto msg = failure(run_text("out_field.lua", plate(R"(, output = { every = 1e-6, fields = { "vonmises" } })") +
                                                         "sim:run()\n"),
                           ErrorKind::Option);
  CHECK_THAT(msg, Contains("unknown or unavailable output field 'vonmises' (did you mean 'von_mises'? this scene has: "));
  CHECK_THAT(msg, Contains("sphlua --list-fields lists every field"));
  // the scalars s:max takes and the vectors and tensors written whole, each once
  for (const char* name : {"rho", "p", "eps_p", "speed", "sigma_xx", "vx", "v", "S", "x", "id"}) {
    INFO(name);
    CHECK(listed(msg, name) == 1);
  }
  CHECK(listed(msg, "von_mises") == 2);  // the suggestion and the list
}
