// A per-particle shock indicator (docs/contact.md, "Dissipation"): how fast
// the particle is compressed, in units of the rate at which sound crosses
// its smoothing length,
//   xi_i = max(-div v_i, 0) h_i / c_i,   div v_i = -(d rho_i/dt) / rho_i
// (d rho/dt from pair pass 1: the continuity sum over the pairs that act,
// mirror ghosts and bodies in contact included), and the weight
//   f_i = xi_i / (xi_i + xi_0)                 in [0, 1).
// A shock smeared over a few h compresses at xi ~ du / (3 c) with du the
// velocity jump: 0.1 and more (a strong one, c -> 0 ahead of it, at
// f -> 1). An elastic wave or a slow contact compresses at xi ~ v / c:
// 2e-3 for an aluminium rod at 10 m/s, 1e-2 for a rubber ball at 2 m/s, and
// f is a few per cent of 1. So a term that belongs to shocks can be scaled
// by f_i (the AV: physics/shock_switch_pass.hpp) and a term that must stay
// away from them by 1 - f_i. Stateless: f follows each evaluation's
// compression, with no memory (unlike the Morris-Monaghan switch, whose
// alpha decays behind a shock over h / (decay c)).
#pragma once
#include <algorithm>

#include "core/types.hpp"

namespace sphlua {

// f_i from d rho/dt, rho, h, c; xi0 > 0. Exactly 0 where the particle
// expands or keeps its density, 1 in the limit of no sound speed (a cold
// gas driven into a wall).
inline Real shock_weight(Real drho, Real rho, Real h, Real c, Real xi0) {
  const Real x = std::max(drho / rho, Real(0)) * h;  // xi_i c_i
  const Real den = x + xi0 * c;
  return den > 0 ? x / den : Real(0);
}

// The weight of pair ij's AV in what the Shaw-Reid correction gives back
// (physics/correction_limiter_pass.hpp): symmetric in i and j, so the
// weighted pair terms stay equal and opposite.
inline Real correction_pair_weight(Real fi, Real fj) { return (1 - fi) * (1 - fj); }

}  // namespace sphlua
