// The names the engine prints for the material models (describe(), the
// passes' names and terms).
#pragma once
#include "api/scene.hpp"

namespace sphlua {

inline const char* eos_name(EosKind k) {
  switch (k) {
    case EosKind::Linear: return "linear";
    case EosKind::MieGruneisen: return "Mie-Grueneisen";
    case EosKind::Tait: return "Tait";
    case EosKind::IdealGas: return "ideal gas";
  }
  return "?";
}

inline const char* strength_name(StrengthKind k) {
  switch (k) {
    case StrengthKind::None: return "none (hydrodynamic)";
    case StrengthKind::Elastic: return "elastic";
    case StrengthKind::VonMises: return "von Mises";
    case StrengthKind::JohnsonCook: return "Johnson-Cook";
  }
  return "?";
}

}  // namespace sphlua
