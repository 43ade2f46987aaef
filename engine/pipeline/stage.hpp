// The stages of a force evaluation, in the order they run (the integrators
// call them: integrators/leapfrog.hpp, predictor_corrector.hpp).
#pragma once

namespace sphlua {

enum class Stage { Work, Neighbours, Pair1, Constitutive, Eos, Pair2, Correction };
inline const char* stage_name(Stage s) {
  switch (s) {
    case Stage::Work: return "work on old pairs";
    case Stage::Neighbours: return "neighbours";
    case Stage::Pair1: return "pair pass 1";
    case Stage::Constitutive: return "constitutive";
    case Stage::Eos: return "eos";
    case Stage::Pair2: return "pair pass 2";
    case Stage::Correction: return "pair pass 3";
  }
  return "?";
}

inline constexpr Stage kStages[] = {Stage::Work, Stage::Neighbours, Stage::Pair1, Stage::Constitutive,
                                    Stage::Eos,  Stage::Pair2,      Stage::Correction};

}  // namespace sphlua
