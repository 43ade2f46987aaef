// A body's initial thermodynamic state from what the deck gives, per
// particle: any of density rho, specific internal energy e, pressure p and
// temperature T; the EOS derives the rest. The engine stores (rho, e) per
// particle (BodySpec::rho, BodySpec::e); the EOS pass computes p and c from
// them before the first step.
//
// What each EOS allows (rho defaults to the material's rho0, e to 0):
//   ideal gas          rho and one of e, p:  e = p / ((gamma - 1) rho)
//   Mie-Grueneisen     rho and one of e, p, T: e from p by inverting
//                      p = (1 - Gamma eta / 2) P_H(eta) + Gamma rho e
//                      (needs Gamma > 0: with Gamma = 0 p does not depend on e)
//   linear, Tait       p depends on rho alone: rho or p (then rho = p^-1(p)),
//                      and e or T
//   T (any EOS)        only with Johnson-Cook strength with cv > 0, whose
//                      T = T_room + e / cv is the temperature the engine uses:
//                      e = cv (T - T_room)
// Refused: two of e, p, T (each fixes the energy); rho with p where p fixes
// rho; rho <= 0; e < 0 (given or derived: p below the EOS's cold pressure);
// T below T_room; and, for the condensed EOS (all but the ideal gas), rho
// outside [rho0 / 2, 2 rho0]: beyond a factor of two the linear and Tait
// fits and the Hugoniot fit of Mie-Grueneisen are far outside the range
// they describe, and a solid starts near its reference state.
#pragma once
#include <limits>
#include <stdexcept>
#include <string>

#include "api/scene.hpp"

namespace sphlua {

// Which of rho, e, p, T the deck gives (for one body).
struct StateKeys {
  bool rho = false, e = false, p = false, T = false;
  bool any() const { return rho || e || p || T; }
};

struct StateValues {
  double rho = std::numeric_limits<double>::quiet_NaN();
  double e = std::numeric_limits<double>::quiet_NaN();
  double p = std::numeric_limits<double>::quiet_NaN();
  double T = std::numeric_limits<double>::quiet_NaN();
};

struct InitialState {
  double rho = 0, e = 0;
};

// The key ("rho", "e", "p", "T") at fault and what is wrong with it.
struct InitialStateError : std::invalid_argument {
  std::string key;
  InitialStateError(std::string k, const std::string& what) : std::invalid_argument(what), key(std::move(k)) {}
};

// Refuses a combination of keys the material cannot honour (before any value is computed).
void check_state_keys(const MaterialSpec& m, const StateKeys& keys);
// The (rho, e) of one particle from its given values (those of `keys`).
InitialState resolve_state(const MaterialSpec& m, const StateKeys& keys, const StateValues& v);

}  // namespace sphlua
