// The stability guards of a run: a particle field that is not finite or a
// density that is not positive, a particle outside the domain or faster
// than max_speed, a time step that is not positive or has collapsed, or one
// that would need more than max_projected_steps steps to t_end. Each
// stops the run with a RunError naming the step, the particle (by body),
// the field and the value: where the run is failing, not where it ends up.
#pragma once
#include <cmath>
#include <functional>
#include <sstream>
#include <string>

#include "api/simulation.hpp"
#include "diagnostics/state_scan.hpp"
#include "integrators/time_step.hpp"
#include "parallel/pair_loop.hpp"
#include "particles/field_visit.hpp"

namespace sphlua {

namespace detail {
inline bool finite_value(double v) { return std::isfinite(v); }
inline bool finite_value(int) { return true; }
inline bool finite_value(unsigned char) { return true; }
template <class M>
bool finite_value(const M& m) { return m.allFinite(); }
}  // namespace detail

template <int D>
class Guards {
 public:
  using Vec = typename Dim<D>::Vec;
  // who(i): "particle k of body 'name'" for the messages.
  using Namer = std::function<std::string(std::size_t)>;

  // The default bounds are generous on purpose: they must never stop a
  // physical run, only a runaway. A particle flung out by an instability
  // accelerates without bound and crosses 100 x any physical speed within a
  // few steps; in an impact the particle speeds stay of the order of the
  // impact speed and below the sound speed of the compressed material. The
  // domain holds everything that moves no faster than twice the fastest
  // initial particle for the whole run, plus 100 scene sizes.
  void set(const SceneSpec& scene, const Particles<D>& P, double dt_first) {
    const auto& g = scene.guards;
    dt_first_ = dt_first;
    double v0 = 0, c0 = 0;
    for (std::size_t i = 0; i < P.owned; ++i) {
      v0 = std::max(v0, static_cast<double>(P.v[i].norm()));
      c0 = std::max(c0, static_cast<double>(P.c[i]));
    }
    max_speed_ = g.max_speed > 0 ? g.max_speed : 100.0 * std::max(v0, c0);
    if (g.domain_given) {
      for (int d = 0; d < D; ++d) { lo_[d] = g.domain_min[d]; hi_[d] = g.domain_max[d]; }
      return;
    }
    Vec lo = P.x[0], hi = P.x[0];
    for (std::size_t i = 0; i < P.owned; ++i) { lo = lo.cwiseMin(P.x[i]); hi = hi.cwiseMax(P.x[i]); }
    double size = 0;
    for (int d = 0; d < D; ++d) size = std::max(size, static_cast<double>(hi[d] - lo[d]));
    for (std::size_t i = 0; i < P.owned; ++i) size = std::max(size, static_cast<double>(P.h[i]));
    const double travel = scene.t_end > 0 ? 2.0 * v0 * scene.t_end : 0.0;
    const double margin = 100.0 * size + travel;
    for (int d = 0; d < D; ++d) { lo_[d] = lo[d] - margin; hi_[d] = hi[d] + margin; }
  }

  // Throws RunError when a guard fires after step `step` at time t with the
  // next time step dt.
  void check(const SceneSpec& scene, const Particles<D>& P, long step, double t, double dt, const Namer& who) const {
    // One fused pass decides whether any guard fires; only then do the scans
    // below run, one per check, to name the field and the particle.
    if (state_suspect(P, lo_, hi_, max_speed_)) diagnose(scene, P, step, t, who);
    if (!(dt > 0) || !std::isfinite(dt)) {
      std::ostringstream o;
      o << "numerical failure at step " << step << ", t = " << t << ": the time step is not a positive number (dt = "
        << dt << "): ";
      const TimeStepLimit lim = time_step_limit(scene, P);
      if (lim.term == TimeStepLimit::Term::None || std::isinf(dt))
        o << "no sound speed, velocity or acceleration limits it (every particle at rest, in a material without a "
             "sound speed)";
      else
        o << "it is set by " << limit_text(scene, P, lim, who) << "; " << limit_hint(scene, P, lim);
      throw RunError(o.str());
    }
    if (dt_first_ > 0 && dt < scene.guards.dt_collapse * dt_first_) {
      // Name the particle that sets the step: where the run is failing.
      std::size_t worst = 0;
      Real fastest = -1;
      for (std::size_t i = 0; i < P.owned; ++i) {
        const Real s = (P.c[i] + P.v[i].norm()) / P.h[i];
        if (s > fastest) { fastest = s; worst = i; }
      }
      std::ostringstream o;
      o << "time step collapsed at step " << step << ", t = " << t << ": dt = " << dt << " < " << scene.guards.dt_collapse
        << " x the first dt " << dt_first_ << "; the fastest signal is at " << who(worst) << " (c = " << P.c[worst]
        << ", |v| = " << P.v[worst].norm() << "), x = (";
      for (int d = 0; d < D; ++d) o << (d ? ", " : "") << P.x[worst][d];
      o << ")";
      throw RunError(o.str());
    }
    // Projected cost: a time step that would take more steps to t_end than
    // any run can afford. The collapse guard above cannot see a step that is
    // absurd from the first one on (K = 1e30: dt = 3e-18 s).
    const double remaining = scene.t_end > 0 ? (scene.t_end - t) / dt : 0.0;
    if (scene.guards.max_projected_steps > 0 && remaining > scene.guards.max_projected_steps) {
      const TimeStepLimit lim = time_step_limit(scene, P);
      std::ostringstream o;
      o.precision(3);
      o << "projected cost at step " << step << ", t = " << t << ": dt = " << dt << " s needs " << remaining
        << " more steps to reach t_end = " << scene.t_end << " s, above max_projected_steps = "
        << scene.guards.max_projected_steps << ". The time step is set by " << limit_text(scene, P, lim, who) << "; "
        << limit_hint(scene, P, lim)
        << ". If the run is meant to take that many steps, raise the limit: sph.simulation{ max_projected_steps = N }";
      throw RunError(o.str());
    }
  }

  // "the sound speed c = 1.9e13 m/s of particle 3 of body 'bar' (material 'hard', h = 3.2e-4 m)"
  static std::string limit_text(const SceneSpec& scene, const Particles<D>& P, const TimeStepLimit& lim, const Namer& who) {
    using Term = TimeStepLimit::Term;
    std::ostringstream o;
    o.precision(3);
    if (lim.term == Term::Fixed) {
      o << "the deck: a fixed dt = " << scene.dt << " s (sph.simulation{ dt = ... })";
      return o.str();
    }
    const std::size_t i = lim.particle;
    switch (lim.term) {
      case Term::SoundSpeed: o << "the sound speed c = " << lim.value << " m/s"; break;
      case Term::Speed: o << "the speed |v| = " << lim.value << " m/s"; break;
      case Term::Viscosity: o << "the artificial viscosity's compression term 1.2 beta mu_max = " << lim.value << " m/s"; break;
      case Term::Acceleration: o << "the acceleration |a| = " << lim.value << " m/s^2 (dt = 0.25 sqrt(h / |a|))"; break;
      default: break;
    }
    if (lim.overflow) {
      o << " (not a finite number: v = (";
      for (int d = 0; d < D; ++d) o << (d ? ", " : "") << P.v[i][d];
      o << "), c = " << P.c[i] << ")";
    }
    o << " of " << who(i) << " (material '" << scene.materials[static_cast<std::size_t>(P.material[i])].name
      << "', h = " << P.h[i] << " m)";
    return o.str();
  }

  // What to check, by the term that sets dt.
  static std::string limit_hint(const SceneSpec& scene, const Particles<D>& P, const TimeStepLimit& lim) {
    using Term = TimeStepLimit::Term;
    const std::size_t i = lim.particle;
    const std::string material = lim.term == Term::Fixed ? std::string() : scene.materials[static_cast<std::size_t>(P.material[i])].name;
    const std::string body = lim.term == Term::Fixed ? std::string() : scene.bodies[static_cast<std::size_t>(P.body[i])].name;
    switch (lim.term) {
      case Term::Fixed: return "choose a larger dt or leave it unset (the CFL step)";
      case Term::SoundSpeed: return "check the EOS parameters of material '" + material + "' (its sound speed comes from them)";
      case Term::Speed: return "check the velocity of body '" + body + "' (and what accelerates it)";
      case Term::Viscosity: return "check the viscosity's beta and what compresses body '" + body + "' this fast";
      case Term::Acceleration: return "a force this large on body '" + body + "' is not physical (gravity, a contact, a pressure)";
      default: return "";
    }
  }

  // State between steps (checkpoints).
  double max_speed() const { return max_speed_; }
  double dt_first() const { return dt_first_; }
  const Vec& domain_lo() const { return lo_; }
  const Vec& domain_hi() const { return hi_; }
  void restore(double max_speed, const Vec& lo, const Vec& hi, double dt_first) {
    max_speed_ = max_speed;
    lo_ = lo;
    hi_ = hi;
    dt_first_ = dt_first;
  }

 private:
  // The per-check scans behind check()'s fast path. rho <= 0 first: it is
  // the cause, a NaN sound speed from it the symptom. Each scan runs in
  // parallel and names the lowest failing index, as a serial scan would (the
  // same diagnosis for any thread count).
  void diagnose(const SceneSpec& scene, const Particles<D>& P, long step, double t, const Namer& who) const {
    auto fail = [&](std::size_t i, const std::string& what) {
      std::ostringstream o;
      o.precision(10);
      o << "numerical failure at step " << step << ", t = " << t << ": " << who(i) << ": " << what << "; x = (";
      for (int d = 0; d < D; ++d) o << (d ? ", " : "") << P.x[i][d];
      o << "), v = (";
      for (int d = 0; d < D; ++d) o << (d ? ", " : "") << P.v[i][d];
      o << ")";
      throw RunError(o.str());
    };
    const std::size_t n = P.owned;
    if (const std::size_t i = first_particle_where(n, [&](std::size_t k) { return !(P.rho[k] > 0); }); i < n) {
      std::ostringstream o;
      o << "field 'rho' is not positive (rho = " << P.rho[i] << ")";
      fail(i, o.str());
    }
    // Every field, so that a NaN born in a rate or the stress (a, S, L, ...) is
    // caught the step it appears, naming the field, not steps later in x.
    visit_fields(P, [&](const char* name, const auto& f) {
      if (const std::size_t i = first_particle_where(n, [&](std::size_t k) { return !detail::finite_value(f[k]); }); i < n)
        fail(i, std::string("field '") + name + "' is not finite (NaN or Inf)");
    });
    auto inside = [&](std::size_t i) {
      bool in = true;
      for (int d = 0; d < D; ++d) in = in && P.x[i][d] >= lo_[d] && P.x[i][d] <= hi_[d];
      return in;
    };
    auto too_fast = [&](std::size_t i) { return max_speed_ > 0 && P.v[i].norm() > max_speed_; };
    if (const std::size_t i = first_particle_where(n, [&](std::size_t k) { return !inside(k) || too_fast(k); }); i < n) {
      if (!inside(i)) {
        std::ostringstream o;
        o << "field 'x' left the domain [(";
        for (int d = 0; d < D; ++d) o << (d ? ", " : "") << lo_[d];
        o << "), (";
        for (int d = 0; d < D; ++d) o << (d ? ", " : "") << hi_[d];
        o << ")]" << (scene.guards.domain_given ? "" : " (the default: the initial bounding box grown by 100 of its sizes; set sph.simulation{ domain = ... } if this is physical)");
        fail(i, o.str());
      }
      std::ostringstream o;
      o << "field 'v': speed " << P.v[i].norm() << " exceeds max_speed = " << max_speed_
        << (scene.guards.max_speed > 0 ? "" : " (the default: 100 x the largest initial speed or sound speed; set sph.simulation{ max_speed = ... } if this is physical)");
      fail(i, o.str());
    }
  }

  Vec lo_ = Vec::Zero(), hi_ = Vec::Zero();
  double max_speed_ = 0;
  double dt_first_ = 0;
};

}  // namespace sphlua
