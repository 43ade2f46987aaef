// The time step of the next step (docs/formulation.md 10): the CFL limit
// over the particles, dt = cfl h / (c + |v| + 1.2 (alpha c + beta mu_max))
// (the AV term when viscosity is on), and the acceleration limit
// 0.25 sqrt(h / |a|); or the scene's fixed dt. time_step_limit() names the
// particle and the term that set it, for the guards' diagnoses.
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

// Which particle and which of its signals sets the time step.
struct TimeStepLimit {
  enum class Term { None, Fixed, SoundSpeed, Speed, Viscosity, Acceleration };
  Term term = Term::None;  // None: nothing limits it (no sound speed, velocity or acceleration anywhere)
  std::size_t particle = 0;
  double dt = std::numeric_limits<double>::infinity();  // the particle's own limit (0 or NaN: a signal overflowed)
  double value = 0;        // the signal: c, |v|, the AV's compression term 1.2 beta mu_max [m/s], or |a| [m/s^2]
  bool overflow = false;   // the signal is not a finite number (|v| of a finite v can overflow: v = 1e300)
};

// The serial scan behind a diagnosis (never on the step's path): the
// particle with the smallest limit, a limit that is not a positive number
// first (the lowest such index, so the diagnosis is the same for any thread
// count), and the largest term of its sum.
template <int D>
TimeStepLimit time_step_limit(const SceneSpec& scene, const Particles<D>& P) {
  TimeStepLimit out;
  if (scene.dt > 0) {
    out.term = TimeStepLimit::Term::Fixed;
    out.dt = scene.dt;
    return out;
  }
  using Term = TimeStepLimit::Term;
  const bool av = P.fields.viscosity;
  const double alpha = scene.viscosity.alpha, beta = scene.viscosity.beta;
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < P.owned; ++i) {
    const double c = P.c[i], speed = P.v[i].norm();
    const double visc = av ? 1.2 * (alpha * c + beta * P.mu_max[i]) : 0.0;
    const double dt_cfl = scene.cfl * P.h[i] / (c + speed + visc);
    const double accel = P.fixed[i] ? 0.0 : P.a[i].norm();
    const double dt_acc = accel > 0 ? 0.25 * std::sqrt(P.h[i] / accel) : inf;
    const bool bad = !(dt_cfl > 0) || !(dt_acc > 0);  // 0 or NaN
    const double dt_i = bad ? (std::isnan(dt_cfl) || std::isnan(dt_acc) ? std::nan("") : 0.0) : std::min(dt_cfl, dt_acc);
    if (!bad && !(dt_i < out.dt)) continue;
    out.particle = i;
    out.dt = dt_i;
    auto set = [&](Term t, double v) { out.term = t; out.value = v; };
    if (bad) {  // the signal that is not a finite number
      if (!std::isfinite(speed)) set(Term::Speed, speed);
      else if (!std::isfinite(c)) set(Term::SoundSpeed, c);
      else if (!std::isfinite(visc)) set(Term::Viscosity, visc);
      else if (!std::isfinite(accel)) set(Term::Acceleration, accel);
      else set(Term::SoundSpeed, c);  // finite signals and h <= 0 or c < 0: named by the sound speed
    } else if (dt_acc < dt_cfl) {
      set(Term::Acceleration, accel);
    } else {
      // The sum's parts by what drives them: the sound speed (with the AV's
      // alpha term, proportional to it), the speed, and the AV's compression term.
      const double sound = c * (av ? 1 + 1.2 * alpha : 1.0), compression = av ? 1.2 * beta * P.mu_max[i] : 0.0;
      if (compression > sound && compression > speed) set(Term::Viscosity, compression);
      else if (speed > sound) set(Term::Speed, speed);
      else set(Term::SoundSpeed, c);
    }
    out.overflow = !std::isfinite(out.value);
    if (bad) return out;
  }
  if (!(out.dt < std::numeric_limits<double>::infinity())) out.term = Term::None;
  return out;
}

}  // namespace sphlua
