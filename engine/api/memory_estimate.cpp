// bytes_per_particle (api/simulation.hpp): the engine's peak heap per
// particle, measured by tests/unit/test_memory.cpp on blocks with strength,
// AV and the correction, leapfrog and predictor-corrector, at hdx = 1.3 and
// skin 0.2 (the defaults), with a margin, split into what every particle
// holds (its fields and their ghost slack) and what grows with its
// neighbour count (pair candidates, pair slots and their per-pair values).
#include <algorithm>
#include <cmath>

#include "api/memory_estimate.hpp"
#include "api/simulation.hpp"

namespace sphlua {

namespace {
// [dim - 1]: bytes per particle at the defaults. Measured (heap after two
// steps, strength + AV + correction, hdx 1.3 and 2.0): 1-D 408 (leapfrog),
// 511 (predictor-corrector); 2-D 1166, 1277, 2248 at hdx 2 (the leapfrog
// keeps per-pair values in 2-D); 3-D 1006, 1117, 2092 at hdx 2 (a 30^3
// block: its bulk has more neighbours). Fitted as fields + pairs x growth,
// 2-D 375 + 791, 3-D 595 + 411, then raised for the predictor-corrector's
// copies (111 B), the bulk's neighbours and effects not in the test
// (artificial stress, XSPH, mirror ghosts).
constexpr double kFields[3] = {400, 550, 750};
constexpr double kPairs[3] = {250, 950, 650};
constexpr double kDefaultReach = 1.3 * 1.2;  // hdx (1 + skin)
// Pair candidates per particle at the defaults: the lattice sites within
// (1 + skin) 2 h of a site, 2 r, pi r^2, 4/3 pi r^3 for r = 2 hdx (1 + skin).
constexpr double kCandidates[3] = {2 * 3.12, 3.14159 * 3.12 * 3.12, 4.18879 * 3.12 * 3.12 * 3.12};
}  // namespace

double bytes_per_particle(int dim, double hdx, double skin, double particles) {
  if (dim < 1 || dim > 3) dim = 3;
  const double reach = hdx > 0 && skin >= 0 && std::isfinite(hdx * (1 + skin)) ? hdx * (1 + skin) : kDefaultReach;
  // A particle has at most every other particle as a neighbour.
  const double growth = std::min(std::pow(reach / kDefaultReach, dim), std::max(1.0, particles / kCandidates[dim - 1]));
  return kFields[dim - 1] + kPairs[dim - 1] * growth;
}

double bytes_per_particle(int dim, double hdx, double skin) { return bytes_per_particle(dim, hdx, skin, 1e300); }

}  // namespace sphlua
