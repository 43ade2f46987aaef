// What both lattice fills (lattice.cpp: the axis-aligned cubic one;
// lattice_kinds.cpp: the rotated and close-packed ones) share: the nudge
// of a site's coordinates before the shape is asked whether it holds the
// site, so that a site on a face counts the same whichever way its
// coordinate was rounded, and the largest fill they attempt.
#pragma once
#include <algorithm>
#include <cmath>

namespace sphlua::lattice_bounds {

inline constexpr double kTol = 1e-9;           // nudge in units of dx
inline constexpr double kRelRoundoff = 1e-13;  // ~450 ulp: above the error of o + (k + 1/2) dx
inline constexpr double kMaxSites = 4.0e9;     // refuse fills that would take minutes and many GB

inline double nudged(double p, double dx) { return p + std::max(kTol * dx, kRelRoundoff * std::abs(p)); }

}  // namespace sphlua::lattice_bounds
