// Effects compiled out (pipeline/compiled_effects.hpp): a switch known at
// compile time instantiates only its branch, and a scene asking for an effect
// the build lacks is refused with the option named.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>
#include <type_traits>

#include "pipeline/compiled_effects.hpp"
#include "pipeline/dispatch.hpp"

using namespace sphlua;

namespace {

struct Refused : std::runtime_error {
  Refused(std::string opt, const std::string& what) : std::runtime_error(what), option(std::move(opt)) {}
  std::string option;
};

constexpr unsigned kNoXsph = static_cast<unsigned>(Effect::Xsph);

}  // namespace

TEST_CASE("compiled effects: a compile-time switch instantiates only its branch", "[pipeline]") {
  // Instantiating B = true would fail to compile (the static_assert): the
  // std::false_type argument must not reach that branch.
  auto make = []<bool A, bool B>() -> int {
    if constexpr (B) static_assert(!B, "the compiled-out branch was instantiated");
    return A ? 1 : 0;
  };
  CHECK(dispatch_bools(make, true, std::false_type{}) == 1);
  CHECK(dispatch_bools(make, false, std::false_type{}) == 0);
  // run-time bools still reach both branches
  auto both = []<bool A, bool B>() -> int { return (A ? 2 : 0) + (B ? 1 : 0); };
  CHECK(dispatch_bools(both, true, true) == 3);
  CHECK(dispatch_bools(both, false, true) == 1);
}

TEST_CASE("compiled effects: a build without an effect refuses a scene that needs it", "[pipeline]") {
  // the switch of a compiled-out effect is std::false_type, of a compiled one a bool
  static_assert(std::is_same_v<decltype(effect_switch<Effect::Xsph, Refused, kNoXsph>(false, "xsph")), std::false_type>);
  static_assert(std::is_same_v<decltype(effect_switch<Effect::Viscosity, Refused, kNoXsph>(true, "viscosity")), bool>);
  CHECK(effect_switch<Effect::Viscosity, Refused, kNoXsph>(true, "viscosity"));
  CHECK_NOTHROW(effect_switch<Effect::Xsph, Refused, kNoXsph>(false, "xsph"));
  try {
    effect_switch<Effect::Xsph, Refused, kNoXsph>(true, "xsph");
    FAIL("a scene with XSPH ran on a build without it");
  } catch (const Refused& e) {
    CHECK(e.option == "xsph");
    CHECK(std::string(e.what()).find("built without xsph") != std::string::npos);
  }
  CHECK(!std::is_same_v<decltype(switch_and(std::false_type{}, true)), bool>);
  CHECK(switch_and(true, true));
  CHECK(!switch_and(true, false));
}

TEST_CASE("compiled effects: the tested build contains every effect", "[pipeline]") {
  for (Effect e : {Effect::Strength, Effect::Viscosity, Effect::Correction, Effect::ArtificialStress, Effect::Xsph,
                   Effect::Contact, Effect::Friction})
    CHECK(effect_compiled(e));
}
