// Which effects this build of the engine contains. A normal build has all of
// them; configuring with -DSPHLUA_WITHOUT="viscosity;xsph;..." compiles the
// named ones out: their passes are never instantiated, and a scene asking for
// one is refused before any work. Such a build exists to measure what a
// disabled effect costs in the full build (the target: at most 2 %), by running
// the same scene on both (tools/bench --cases disabled).
#pragma once

#include <string>
#include <type_traits>

namespace sphlua {

enum class Effect : unsigned {
  Strength = 1u << 0,          // deviatoric stress, plasticity, the velocity gradient
  Viscosity = 1u << 1,         // Monaghan AV (and its switches)
  Correction = 1u << 2,        // Shaw-Reid acceleration correction
  ArtificialStress = 1u << 3,  // Monaghan's anti-clumping stress
  Xsph = 1u << 4,              // XSPH velocity smoothing
  Contact = 1u << 5,           // compression-only contact between bodies
  Friction = 1u << 6,          // Coulomb friction on walls
};

#ifndef SPHLUA_STRIPPED_EFFECTS
#define SPHLUA_STRIPPED_EFFECTS 0u
#endif
inline constexpr unsigned kStrippedEffects = SPHLUA_STRIPPED_EFFECTS;

constexpr bool effect_compiled(Effect e, unsigned stripped = kStrippedEffects) {
  return (stripped & static_cast<unsigned>(e)) == 0u;
}

// The CMake spelling of each effect (SPHLUA_WITHOUT's list items).
inline const char* effect_cmake_name(Effect e) {
  switch (e) {
    case Effect::Strength: return "strength";
    case Effect::Viscosity: return "viscosity";
    case Effect::Correction: return "correction";
    case Effect::ArtificialStress: return "artificial_stress";
    case Effect::Xsph: return "xsph";
    case Effect::Contact: return "contact";
    case Effect::Friction: return "friction";
  }
  return "?";
}

// The run-time switch of an effect: the bool itself when the effect is
// compiled, std::false_type when it is not (the pair passes then have only
// their "off" variants: pipeline/pair_flags.hpp). Throws
// `Refusal(option, message)` when a scene asks for an effect the build does
// not have.
template <Effect E, class Refusal, unsigned Stripped = kStrippedEffects>
auto effect_switch(bool on, const char* option) {
  if constexpr (effect_compiled(E, Stripped)) {
    return on;
  } else {
    if (on)
      throw Refusal(option, std::string("this sphlua was built without ") + effect_cmake_name(E) +
                                " (CMake option SPHLUA_WITHOUT); rebuild without that option to use it");
    return std::false_type{};
  }
}

}  // namespace sphlua
