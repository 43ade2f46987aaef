// The time step of the next step (docs/formulation.md 10): the CFL limit
// over the particles, dt = cfl h / (c + |v| + 1.2 (alpha c + beta mu_max))
// (the AV term when viscosity is on), and the acceleration limit
// 0.25 sqrt(h / |a|); or the scene's fixed dt.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>

#include "api/scene.hpp"
#include "particles/particles.hpp"

namespace sphlua {

template <int D>
double next_time_step(const SceneSpec& scene, const Particles<D>& P) {
  if (scene.dt > 0) return scene.dt;
  const bool av = P.fields.viscosity;
  const Real alpha = scene.viscosity.alpha, beta = scene.viscosity.beta;
  Real dt = std::numeric_limits<Real>::infinity();
  // the acceleration limit 0.25 sqrt(h/|a|) from min h^2/|a|^2, its two
  // square roots taken once after the loop instead of per particle
  Real ha2 = std::numeric_limits<Real>::infinity();
  const long n = static_cast<long>(P.owned);
#pragma omp parallel for schedule(static) reduction(min : dt, ha2) if (n > 4096)
  for (long i = 0; i < n; ++i) {
    Real denom = P.c[i] + P.v[i].norm();
    if (av) denom += 1.2 * (alpha * P.c[i] + beta * P.mu_max[i]);
    dt = std::min(dt, scene.cfl * P.h[i] / denom);
    const Real a2 = P.fixed[i] ? 0.0 : P.a[i].squaredNorm();  // a fixed particle's a is not applied
    if (a2 > 0) ha2 = std::min(ha2, P.h[i] * P.h[i] / a2);
  }
  if (ha2 < std::numeric_limits<Real>::infinity()) dt = std::min(dt, 0.25 * std::sqrt(std::sqrt(ha2)));
  return dt;
}

}  // namespace sphlua
