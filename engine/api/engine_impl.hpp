// Definitions of Engine<D>, included by one translation unit per dimension
// (engine_1d.cpp, engine_2d.cpp, engine_3d.cpp) so that the three
// instantiations, each with its pipeline of templated passes, compile in
// parallel.
#pragma once
#include "api/engine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>

#include "boundaries/mirror_planes.hpp"
#include "diagnostics/state_scan.hpp"
#include "boundaries/wall_friction.hpp"
#include "io/checkpoint.hpp"
#include "io/progress.hpp"
#include "particles/field_visit.hpp"
#include "io/series_csv.hpp"
#include "io/snapshot_writer.hpp"
#include "kernels/cubic_spline.hpp"
#include "kernels/wendland_c2.hpp"
#include "neighbors/neighbour_pass.hpp"
#include "parallel/pair_loop.hpp"
#include "parallel/threads.hpp"
#include "physics/artificial_stress.hpp"
#include "physics/av_switch_pass.hpp"
#include "physics/balsara_pass.hpp"
#include "physics/body_force_pass.hpp"
#include "physics/constitutive_pass.hpp"
#include "physics/continuity_pass.hpp"
#include "physics/gradient_correction_pass.hpp"
#include "physics/correction_pass.hpp"
#include "physics/momentum_pass.hpp"
#include "physics/plane_stress.hpp"
#include "physics/work_pass.hpp"
#include "physics/xsph_pass.hpp"
#include "pipeline/compiled_effects.hpp"
#include "pipeline/dispatch.hpp"

namespace sphlua {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
const char* eos_name(EosKind k) {
  switch (k) {
    case EosKind::Linear: return "linear";
    case EosKind::MieGruneisen: return "Mie-Grueneisen";
    case EosKind::Tait: return "Tait";
    case EosKind::IdealGas: return "ideal gas";
  }
  return "?";
}
const char* strength_name(StrengthKind k) {
  switch (k) {
    case StrengthKind::None: return "none (hydrodynamic)";
    case StrengthKind::Elastic: return "elastic";
    case StrengthKind::VonMises: return "von Mises";
    case StrengthKind::JohnsonCook: return "Johnson-Cook";
  }
  return "?";
}
}  // namespace

template <int D>
Engine<D>::Engine(SceneSpec scene) : scene_(std::move(scene)) {
  if (scene_.integrator == IntegratorKind::PredictorCorrector) integrator_.template emplace<PredictorCorrector<D>>();
  build_particles();
  if (scene_.reorder_every < 0)
    throw SceneError("reorder_every", "reorder_every must be 0 (never reorder) or a number of steps >= 1");
  if (scene_.reorder_every > 0) reorder_particles();  // before any pass keeps an index
  build_pipeline();
  const int nb = static_cast<int>(scene_.bodies.size());
  body_pair_force_.assign(nb * nb, Vec::Zero());
  contact_closed_.assign(nb * nb, 0);
  ctx_ = std::make_unique<StepContext<D>>(StepContext<D>{P_, pairs_, active_, body_force_, body_pair_force_, contact_closed_, stress_weight_, 0.0});
  ctx_->bodies = nb;
  ctx_->cut_pairs = &cut_pairs_;
  ctx_->store = &pair_store_;
  if (scene_.reorder_every > 0) ctx_->reorder_point = [this] { maybe_reorder(); };
  getters_ = scalar_fields(P_);
  for (const auto& f : scene_.output.fields)
    if (!getters_.count(f) && f != "x" && f != "v" && f != "a" && f != "S" && f != "a_av")
      throw SceneError("output.fields", "unknown or unavailable output field '" + f + "'");
}

template <int D>
Engine<D>::~Engine() = default;

template <int D>
void Engine<D>::build_particles() {
  std::size_t n = 0;
  for (const auto& b : scene_.bodies) n += b.x.size();
  FieldSet fs;
  for (const auto& b : scene_.bodies)
    if (scene_.materials[b.material].strength.kind != StrengthKind::None) fs.strength = true;
  fs.viscosity = scene_.viscosity.enabled;
  fs.correction = fs.viscosity && scene_.correction.kind != CorrectionKind::Off;
  fs.artificial_stress = scene_.artificial_stress.enabled;
  fs.xsph = scene_.xsph.enabled;
  // both switches give each particle its own alpha (alpha_av)
  fs.av_switch = fs.viscosity && scene_.viscosity.av_switch != AvSwitch::None;
  if (fs.av_switch && !(scene_.viscosity.alpha > 0))
    throw SceneError("switch", "an AV switch scales alpha (and beta with it): it needs viscosity alpha > 0");
  fs.work_velocity = fs.viscosity && scene_.integrator == IntegratorKind::Leapfrog;
  if (fs.artificial_stress && !fs.strength)
    throw SceneError("artificial_stress", "artificial stress acts on the stress tensor: it needs a material with strength");
  if (scene_.planar == Planar::Stress) {
    if (D != 2) throw SceneError("planar", "plane stress is a 2-D option (this scene has dim = " + std::to_string(D) + ")");
    for (const auto& m : scene_.materials)
      if (m.strength.kind == StrengthKind::None)
        throw SceneError("planar", "plane stress (sigma_zz = 0) needs every material to have strength, and material '" +
                                       m.name + "' has none (a fluid sheet would simply flow at zero pressure)");
    fs.plane_stress = true;
  }
  for (const auto& pl : scene_.planes) {
    if (!(pl.friction >= 0))
      throw SceneError("friction", "plane '" + pl.name + "': friction must be >= 0");
    if (pl.friction > 0 && pl.kind == PlaneKind::NoSlip)
      throw SceneError("friction", "plane '" + pl.name + "': friction applies to a free-slip wall (a no-slip wall already holds its particles)");
    if (pl.friction > 0) fs.friction = true;
  }
  // A build without some effects (pipeline/compiled_effects.hpp) refuses a
  // scene that needs one here, before anything is allocated.
  effect_switch<Effect::Strength, SceneError>(fs.strength, "strength");
  effect_switch<Effect::Viscosity, SceneError>(fs.viscosity, "viscosity");
  effect_switch<Effect::Correction, SceneError>(fs.correction, "correction");
  effect_switch<Effect::ArtificialStress, SceneError>(fs.artificial_stress, "artificial_stress");
  effect_switch<Effect::Xsph, SceneError>(fs.xsph, "xsph");
  effect_switch<Effect::Friction, SceneError>(fs.friction, "friction");
  effect_switch<Effect::Contact, SceneError>(scene_.bodies.size() > 1 && scene_.contact == ContactMode::CompressionOnly,
                                             "contact");
  if (scene_.gradient_correction && !fs.strength)
    throw SceneError("gradient_correction",
                     "the kernel-gradient correction acts on the velocity gradient, which only a material with strength uses");
  P_.allocate(n, fs);
  body_force_.assign(scene_.bodies.size(), Vec::Zero());

  std::size_t k = 0;
  body_begin_.push_back(0);
  for (std::size_t b = 0; b < scene_.bodies.size(); ++b) {
    const auto& body = scene_.bodies[b];
    const auto& mat = scene_.materials[body.material];
    const Real vol = std::pow(body.dx, D);
    for (std::size_t q = 0; q < body.x.size(); ++q, ++k) {
      for (int d = 0; d < D; ++d) { P_.x[k][d] = body.x[q][d]; P_.v[k][d] = body.v[q][d]; }
      P_.rho[k] = mat.rho0;
      P_.rho0[k] = mat.rho0;
      P_.m[k] = mat.rho0 * vol;
      P_.h[k] = scene_.hdx * body.dx;
      P_.body[k] = static_cast<int>(b);
      P_.material[k] = body.material;
      P_.fixed[k] = body.fixed ? 1 : 0;
      P_.id[k] = static_cast<int>(k);
      if (fs.av_switch) P_.alpha_av[k] = scene_.viscosity.alpha;
    }
    body_begin_.push_back(k);
  }
  // The particle arrays hold them now; the scene's copy (48 B per particle
  // in 3-D) would stay for the whole run. Per-body counts come from body_begin_.
  for (auto& body : scene_.bodies) {
    std::vector<Vec3>().swap(body.x);
    std::vector<Vec3>().swap(body.v);
  }
}

template <int D>
void Engine<D>::build_pipeline() {
  if (scene_.kernel == KernelKind::WendlandC2) build_pipeline_with<WendlandC2<D>>();
  else build_pipeline_with<CubicSpline<D>>();
}

template <int D>
template <class K>
void Engine<D>::build_pipeline_with() {
  // Each switch is a bool, or std::false_type for an effect this build does
  // not contain (then only its "off" passes are instantiated).
  const auto strength = effect_switch<Effect::Strength, SceneError>(P_.fields.strength, "strength");
  const auto av = effect_switch<Effect::Viscosity, SceneError>(scene_.viscosity.enabled, "viscosity");
  const bool multibody = scene_.bodies.size() > 1;
  const auto contact =
      effect_switch<Effect::Contact, SceneError>(multibody && scene_.contact == ContactMode::CompressionOnly, "contact");
  const bool correction = P_.fields.correction;
  const auto art = effect_switch<Effect::ArtificialStress, SceneError>(P_.fields.artificial_stress, "artificial_stress");
  const auto xsph = effect_switch<Effect::Xsph, SceneError>(P_.fields.xsph, "xsph");
  // The leapfrog books the work of the old forces on old pairs (Stage::Work);
  // the predictor-corrector has no such pass: each evaluation books its own.
  const bool leapfrog = scene_.integrator == IntegratorKind::Leapfrog;
  using PassPtr = std::unique_ptr<Pass<D>>;
  const ArtificialStressWeight<D> asw{K::W(1.0 / scene_.hdx, 1.0), scene_.artificial_stress.n};
  const ViscosityParams vp{scene_.viscosity.alpha, scene_.viscosity.beta, scene_.viscosity.eta};

  std::shared_ptr<MirrorGhosts<D>> mirror;
  if (!scene_.planes.empty()) {
    mirror = std::make_shared<MirrorGhosts<D>>(scene_.planes, K::support);
    mirror_ = mirror;
    pipe_.add(std::make_unique<MirrorPass<D>>(mirror, MirrorHook::Velocity));
  }
  // Combinations that cannot occur (artificial stress without strength,
  // contact with one body) return nullptr and are never instantiated.
  // The volume form of the momentum equation goes with the volume-form
  // continuity (physics/stress.hpp); it matters where neighbours' densities
  // differ, i.e. between bodies: one body keeps the mass form's momentum.
  const bool volume = scene_.volume_continuity && multibody;
  if (scene_.volume_continuity && !multibody)
    notes_.push_back("continuity = volume with one body: the momentum equation keeps the sigma/rho^2 form");
  // The leapfrog keeps per-pair values between its pair passes, or recomputes
  // them (neighbors/pair_store.hpp): a compile-time default per dimension.
  bool store = leapfrog && kStorePairsByDefault<D>;
  if (scene_.pair_storage == PairStorage::Recompute) store = false;
  if (scene_.pair_storage == PairStorage::Store) {
    if (!kStoreCompiled<D>) throw SceneError("pair_storage", "storing pair values is compiled for 1-D and 2-D only");
    store = leapfrog;
  }
  // XSPH is fused into the leapfrog's work pass (same old pairs, same velocity).
  const auto xsph_fused = switch_and(xsph, leapfrog);
  if (leapfrog)
    pipe_.add(dispatch_bools([&]<bool A, bool S, bool R, bool C, bool W, bool V, bool St, bool X>() -> PassPtr {
      if constexpr ((R && !S) || (W && !A) || (St && !kStoreCompiled<D>)) return nullptr;
      else return std::make_unique<WorkPass<D, A, S, R, C, W, V, St, X>>(vp, asw, scene_.xsph.eps);
    }, av, strength, art, contact, P_.fields.av_switch, volume, store, xsph_fused));
  if (mirror) pipe_.add(std::make_unique<MirrorPass<D>>(mirror, MirrorHook::Rebuild));
  pairs_.skin = scene_.neighbour_skin;
  pipe_.add(std::make_unique<NeighbourPass<D, K>>(scene_.neighbour_skin, store));
  pipe_.add(dispatch_bools([&]<bool S, bool C, bool Vol, bool St>() -> PassPtr {
    if constexpr (St && !kStoreCompiled<D>) return nullptr;
    else return std::make_unique<ContinuityPass<D, S, C, Vol, St>>(scene_.hdx);
  }, strength, contact, scene_.volume_continuity, store));
  if (scene_.gradient_correction)
    pipe_.add(dispatch_bools([&]<bool C>() -> PassPtr { return std::make_unique<GradientCorrectionPass<D, C>>(); }, contact));
  // after the continuity pass, which decides the contact activity of this
  // evaluation's pairs (XSPH skips inactive pairs; before, it read the last
  // evaluation's activity, indexed for another pair list)
  if constexpr (effect_compiled(Effect::Xsph))
    if (P_.fields.xsph && !leapfrog) pipe_.add(std::make_unique<XsphPass<D>>(scene_.xsph.eps, Stage::Pair1));

  // Point passes: one per material, each with its model as a template argument.
  for (std::size_t mi = 0; mi < scene_.materials.size(); ++mi) {
    const auto& mat = scene_.materials[mi];
    std::vector<int> idx;
    for (std::size_t i = 0; i < P_.size(); ++i)
      if (P_.material[i] == static_cast<int>(mi)) idx.push_back(static_cast<int>(i));
    if (idx.empty()) continue;
    const Real mu = mat.strength.kind == StrengthKind::None ? 0.0 : mat.strength.mu;
    const auto& st = mat.strength;
    // The yield model is a template argument of the strength pass; plane
    // stress (2-D option) has its own pass that also solves d_zz.
    auto add_strength = [&](auto yield) {
      using Y = decltype(yield);
      if constexpr (effect_compiled(Effect::Strength)) {
        if constexpr (D == 2)
          if (P_.fields.plane_stress) { pipe_.add(std::make_unique<PlaneStressPass<Y>>(mat.name, mu, yield, idx)); return; }
        pipe_.add(std::make_unique<StrengthPass<D, Y>>(mat.name, mu, yield, idx));
      }
    };
    if (st.kind == StrengthKind::Elastic) add_strength(NoYield{});
    else if (st.kind == StrengthKind::VonMises && st.hardening == 0.0) add_strength(PerfectPlasticity{st.yield});
    else if (st.kind == StrengthKind::VonMises) add_strength(LinearHardening{st.yield, st.hardening});
    else if (st.kind == StrengthKind::JohnsonCook) {
      const auto& j = st.jc;
      add_strength(JohnsonCook{j.A, j.B, j.n, j.C, j.epsdot0, j.m, j.T_room, j.T_melt, j.cv});
    }
    std::visit([&](const auto& eos) {
      using E = std::decay_t<decltype(eos)>;
      pipe_.add(std::make_unique<EosPass<D, E>>(mat.name, eos, mu, idx, eos_name(mat.eos.kind), P_.fields.plane_stress));
    }, make_eos(mat));
  }

  if constexpr (effect_compiled(Effect::ArtificialStress))
    if (art) pipe_.add(std::make_unique<ArtificialStressPass<D>>(scene_.artificial_stress.eps));
  if (mirror) pipe_.add(std::make_unique<MirrorPass<D>>(mirror, MirrorHook::State));
  const bool sw = P_.fields.av_switch;
  if (sw && scene_.viscosity.av_switch == AvSwitch::MorrisMonaghan)
    pipe_.add(std::make_unique<AvSwitchPass<D>>(scene_.viscosity.alpha_min, scene_.viscosity.alpha, scene_.viscosity.decay));
  if (sw && scene_.viscosity.av_switch == AvSwitch::Balsara)
    pipe_.add(dispatch_bools([&]<bool S>() -> PassPtr { return std::make_unique<BalsaraPass<D, S>>(scene_.viscosity.alpha); },
                             strength));
  pipe_.add(dispatch_bools([&]<bool A, bool S, bool R, bool C, bool M, bool W, bool V, bool St>() -> PassPtr {
    if constexpr ((R && !S) || (C && !M) || (W && !A) || (V && !M) || (St && !kStoreCompiled<D>)) return nullptr;
    else return std::make_unique<MomentumPass<D, A, S, R, C, M, W, V, St>>(vp, asw);
  }, av, strength, art, contact, multibody, sw, volume, store));

  Vec g;
  for (int d = 0; d < D; ++d) g[d] = scene_.gravity[d];
  if (g.squaredNorm() > 0) pipe_.add(std::make_unique<BodyForcePass<D>>(g));

  if (correction && mirror) pipe_.add(std::make_unique<MirrorPass<D>>(mirror, MirrorHook::Viscosity));
  if constexpr (!effect_compiled(Effect::Correction)) {
  } else if (correction) {
    const Real lambda = scene_.correction.lambda;
    pipe_.add(dispatch_bools([&]<bool C>() -> PassPtr {
      switch (scene_.correction.form) {
        case CorrectionForm::Shepard:
          return std::make_unique<ShawReidCorrectionPass<D, K, C, CorrectionVariant::Shepard>>(lambda);
        case CorrectionForm::Conservative:
          return std::make_unique<ShawReidCorrectionPass<D, K, C, CorrectionVariant::Conservative>>(lambda);
        default: return std::make_unique<ShawReidCorrectionPass<D, K, C, CorrectionVariant::Paper>>(lambda);
      }
    }, contact));
    if (scene_.correction.form == CorrectionForm::Conservative && leapfrog)
      pipe_.add(std::make_unique<CorrectionWorkPass<D>>(lambda));
  }
  else if (scene_.correction.kind != CorrectionKind::Off)
    notes_.push_back("correction requested but viscosity is off: there is no AV to correct, no correction pass");
  // Friction last: it needs the wall's normal force (the momentum pass's pair
  // forces) and the tangential force of everything else.
  if constexpr (effect_compiled(Effect::Friction))
    if (P_.fields.friction)
      pipe_.add(dispatch_bools([&]<bool A, bool R, bool W, bool V>() -> PassPtr {
        if constexpr (W && !A) return nullptr;
        else return std::make_unique<WallFrictionPass<D, A, R, W, V>>(mirror, vp, asw);
      }, av, art, sw, volume));
  if (multibody && !contact)
    notes_.push_back("contact = continuum: bodies interact as one continuum and can stick in tension");
}

template <int D>
std::vector<std::string> Engine<D>::passes() const {
  std::vector<std::string> out;
  for (Stage s : {Stage::Work, Stage::Neighbours, Stage::Pair1, Stage::Constitutive, Stage::Eos, Stage::Pair2, Stage::Correction})
    for (const auto& p : pipe_.passes())
      if (p->stage() == s)
        for (const auto& name : p->names()) out.push_back(name);
  return out;
}

template <int D>
std::string Engine<D>::describe() const {
  std::ostringstream o;
  o << "scene: dim " << D << ", " << P_.owned << " particles, kernel " << (scene_.kernel == KernelKind::WendlandC2 ? "Wendland C2" : "cubic spline") << ", hdx " << scene_.hdx << ", ";
  if (scene_.dt > 0) o << "fixed dt " << scene_.dt;
  else o << "CFL " << scene_.cfl;
  o << ", t_end " << scene_.t_end << "\n";
  if (D == 2) o << "2-D: " << (P_.fields.plane_stress ? "plane stress (sigma_zz = 0, thickness tracked)" : "plane strain") << "\n";
  o << "integrator: " << (scene_.integrator == IntegratorKind::Leapfrog
                              ? "leapfrog (kick-drift-kick, 1 force evaluation per step)"
                              : "predictor-corrector (midpoint, 2 force evaluations per step)") << "\n";
  o << "bodies:\n";
  for (std::size_t b = 0; b < scene_.bodies.size(); ++b) {
    const auto& body = scene_.bodies[b];
    o << "  " << body.name << ": " << (body_begin_[b + 1] - body_begin_[b]) << " particles, material "
      << scene_.materials[body.material].name << ", dx " << body.dx << (body.fixed ? ", fixed" : "") << "\n";
  }
  o << "materials:\n";
  for (const auto& m : scene_.materials) {
    o << "  " << m.name << ": rho0 " << m.rho0 << ", EOS " << eos_name(m.eos.kind);
    if (m.eos.kind == EosKind::Linear) o << " (K " << m.eos.K << ")";
    else if (m.eos.kind == EosKind::Tait) o << " (c0 " << m.eos.c0 << ", gamma " << m.eos.gamma << ")";
    else if (m.eos.kind == EosKind::IdealGas) o << " (gamma " << m.eos.gamma << ")";
    else o << " (C " << m.eos.C << ", S " << m.eos.S << ", Gamma " << m.eos.Gamma << ", tension "
           << (m.eos.tension == MgTension::Linear ? "linear" : "cubic") << ")";
    o << ", strength " << strength_name(m.strength.kind);
    if (m.strength.kind != StrengthKind::None) o << " (mu " << m.strength.mu;
    if (m.strength.kind == StrengthKind::VonMises) o << ", yield " << m.strength.yield;
    if (m.strength.kind == StrengthKind::VonMises && m.strength.hardening > 0) o << ", hardening " << m.strength.hardening;
    if (m.strength.kind == StrengthKind::JohnsonCook)
      o << ", A " << m.strength.jc.A << ", B " << m.strength.jc.B << ", n " << m.strength.jc.n << ", C " << m.strength.jc.C;
    if (m.strength.kind != StrengthKind::None) o << ")";
    o << "\n";
  }
  o << "viscosity: ";
  if (scene_.viscosity.enabled) {
    o << "Monaghan, alpha " << scene_.viscosity.alpha << ", beta " << scene_.viscosity.beta << ", eta "
      << scene_.viscosity.eta;
    if (P_.fields.av_switch && scene_.viscosity.av_switch == AvSwitch::Balsara) o << ", Balsara switch";
    else if (P_.fields.av_switch)
      o << ", Morris-Monaghan switch (alpha_min " << scene_.viscosity.alpha_min << ", decay " << scene_.viscosity.decay << ")";
    o << "\n";
  }
  else o << "off\n";
  o << "correction: ";
  if (!P_.fields.correction) o << "off\n";
  else o << "shaw-reid, form "
         << (scene_.correction.form == CorrectionForm::Paper ? "paper" : scene_.correction.form == CorrectionForm::Shepard ? "shepard" : "conservative")
         << ", lambda " << scene_.correction.lambda << "\n";
  o << "contact: "
    << (scene_.contact == ContactMode::CompressionOnly ? "compression-only" : "continuum")
    << (scene_.bodies.size() > 1 ? "" : " (one body: no inter-body pairs)") << "\n";
  o << "pipeline (per step, in order):\n";
  for (Stage s : {Stage::Work, Stage::Neighbours, Stage::Pair1, Stage::Constitutive, Stage::Eos, Stage::Pair2, Stage::Correction})
    for (const auto& p : pipe_.passes())
      if (p->stage() == s) o << "  [" << stage_name(s) << "] " << p->name() << ": " << p->terms() << "\n";
  o << "particle order: ";
  if (scene_.reorder_every > 0)
    o << "Morton curve over cells of h, within each body: at the start and every " << scene_.reorder_every
      << " step(s) (reorder_every = " << scene_.reorder_every << "; field id keeps the build order)\n";
  else o << "build order (reorder_every = 0)\n";
  o << "fields:";
  for (const auto& f : P_.allocated()) o << " " << f;
  o << "\n";
  for (const auto& n : notes_) o << "note: " << n << "\n";
  return o.str();
}

template <int D>
void Engine<D>::add_hook(long every, StepHook hook) {
  if (every < 1) throw SceneError("every", "a hook's period must be at least 1 step");
  hooks_.push_back({every, std::move(hook)});
}

template <int D>
double Engine<D>::next_dt() const {
  if (scene_.dt > 0) return scene_.dt;
  const bool av = P_.fields.viscosity;
  const Real alpha = scene_.viscosity.alpha, beta = scene_.viscosity.beta;
  Real dt = std::numeric_limits<Real>::infinity();
  // the acceleration limit 0.25 sqrt(h/|a|) from min h^2/|a|^2, its two
  // square roots taken once after the loop instead of per particle
  Real ha2 = std::numeric_limits<Real>::infinity();
  const long n = static_cast<long>(P_.owned);
#pragma omp parallel for schedule(static) reduction(min : dt, ha2) if (n > 4096)
  for (long i = 0; i < n; ++i) {
    Real denom = P_.c[i] + P_.v[i].norm();
    if (av) denom += 1.2 * (alpha * P_.c[i] + beta * P_.mu_max[i]);
    dt = std::min(dt, scene_.cfl * P_.h[i] / denom);
    const Real a2 = P_.fixed[i] ? 0.0 : P_.a[i].squaredNorm();  // a fixed particle's a is not applied
    if (a2 > 0) ha2 = std::min(ha2, P_.h[i] * P_.h[i] / a2);
  }
  if (ha2 < std::numeric_limits<Real>::infinity()) dt = std::min(dt, 0.25 * std::sqrt(std::sqrt(ha2)));
  return dt;
}

namespace detail {
inline bool finite_value(double v) { return std::isfinite(v); }
inline bool finite_value(int) { return true; }
inline bool finite_value(unsigned char) { return true; }
template <class M>
bool finite_value(const M& m) { return m.allFinite(); }
}  // namespace detail

// Throws the RunError of a guard that fired at particle i.
template <int D>
void Engine<D>::fail_at(std::size_t i, const std::string& what) const {
  const std::size_t b = static_cast<std::size_t>(P_.body[i]);
  std::ostringstream o;
  o.precision(10);
  o << "numerical failure at step " << step_ << ", t = " << t_ << ": particle " << (i - body_begin_[b])
    << " of body '" << scene_.bodies[b].name << "': " << what << "; x = (";
  for (int d = 0; d < D; ++d) o << (d ? ", " : "") << P_.x[i][d];
  o << "), v = (";
  for (int d = 0; d < D; ++d) o << (d ? ", " : "") << P_.v[i][d];
  o << ")";
  throw RunError(o.str());
}

// The per-check scans behind check_state()'s fast path. rho <= 0 first: it
// is the cause, a NaN sound speed from it the symptom. Each scan runs in
// parallel and names the lowest failing index, as the serial scan did (the
// same diagnosis for any thread count).
template <int D>
void Engine<D>::diagnose_state() const {
  auto fail = [&](std::size_t i, const std::string& what) { fail_at(i, what); };
  const std::size_t n = P_.owned;
  if (const std::size_t i = first_particle_where(n, [&](std::size_t k) { return !(P_.rho[k] > 0); }); i < n) {
    std::ostringstream o;
    o << "field 'rho' is not positive (rho = " << P_.rho[i] << ")";
    fail(i, o.str());
  }
  // Every field, so that a NaN born in a rate or the stress (a, S, L, ...) is
  // caught the step it appears, naming the field, not steps later in x.
  visit_fields(P_, [&](const char* name, const auto& f) {
    if (const std::size_t i = first_particle_where(n, [&](std::size_t k) { return !detail::finite_value(f[k]); }); i < n)
      fail(i, std::string("field '") + name + "' is not finite (NaN or Inf)");
  });
  auto inside = [&](std::size_t i) {
    bool in = true;
    for (int d = 0; d < D; ++d) in = in && P_.x[i][d] >= domain_lo_[d] && P_.x[i][d] <= domain_hi_[d];
    return in;
  };
  auto too_fast = [&](std::size_t i) { return max_speed_ > 0 && P_.v[i].norm() > max_speed_; };
  if (const std::size_t i = first_particle_where(n, [&](std::size_t k) { return !inside(k) || too_fast(k); }); i < n) {
    if (!inside(i)) {
      std::ostringstream o;
      o << "field 'x' left the domain [(";
      for (int d = 0; d < D; ++d) o << (d ? ", " : "") << domain_lo_[d];
      o << "), (";
      for (int d = 0; d < D; ++d) o << (d ? ", " : "") << domain_hi_[d];
      o << ")]" << (scene_.guards.domain_given ? "" : " (the default: the initial bounding box grown by 100 of its sizes; set sph.simulation{ domain = ... } if this is physical)");
      fail(i, o.str());
    }
    if (too_fast(i)) {
      std::ostringstream o;
      o << "field 'v': speed " << P_.v[i].norm() << " exceeds max_speed = " << max_speed_
        << (scene_.guards.max_speed > 0 ? "" : " (the default: 100 x the largest initial speed or sound speed; set sph.simulation{ max_speed = ... } if this is physical)");
      fail(i, o.str());
    }
  }
}

template <int D>
void Engine<D>::check_state() const {
  // One fused pass decides whether any guard fires; only then do the scans
  // below run, one per check, to name the field and the particle.
  if (state_suspect(P_, domain_lo_, domain_hi_, max_speed_)) diagnose_state();
  if (!(dt_ > 0) || !std::isfinite(dt_)) {
    std::ostringstream o;
    o << "numerical failure at step " << step_ << ", t = " << t_ << ": the time step is not a positive number (dt = "
      << dt_ << "): no sound speed, velocity or acceleration limits it";
    throw RunError(o.str());
  }
  if (dt_first_ > 0 && dt_ < scene_.guards.dt_collapse * dt_first_) {
    // Name the particle that sets the step: where the run is failing.
    std::size_t worst = 0;
    Real fastest = -1;
    for (std::size_t i = 0; i < P_.owned; ++i) {
      const Real s = (P_.c[i] + P_.v[i].norm()) / P_.h[i];
      if (s > fastest) { fastest = s; worst = i; }
    }
    const std::size_t b = static_cast<std::size_t>(P_.body[worst]);
    std::ostringstream o;
    o << "time step collapsed at step " << step_ << ", t = " << t_ << ": dt = " << dt_ << " < " << scene_.guards.dt_collapse
      << " x the first dt " << dt_first_ << "; the fastest signal is at particle " << (worst - body_begin_[b])
      << " of body '" << scene_.bodies[b].name << "' (c = " << P_.c[worst] << ", |v| = " << P_.v[worst].norm() << "), x = (";
    for (int d = 0; d < D; ++d) o << (d ? ", " : "") << P_.x[worst][d];
    o << ")";
    throw RunError(o.str());
  }
}

// The default bounds are generous on purpose: they must never stop a
// physical run, only a runaway. A particle flung out by an instability
// accelerates without bound and crosses 100 x any physical speed within a
// few steps; in an impact the particle speeds stay of the order of the
// impact speed and below the sound speed of the compressed material. The
// domain holds everything that moves no faster than twice the fastest
// initial particle for the whole run, plus 100 scene sizes.
template <int D>
void Engine<D>::set_guards() {
  const auto& g = scene_.guards;
  double v0 = 0, c0 = 0;
  for (std::size_t i = 0; i < P_.owned; ++i) {
    v0 = std::max(v0, static_cast<double>(P_.v[i].norm()));
    c0 = std::max(c0, static_cast<double>(P_.c[i]));
  }
  max_speed_ = g.max_speed > 0 ? g.max_speed : 100.0 * std::max(v0, c0);
  if (g.domain_given) {
    for (int d = 0; d < D; ++d) { domain_lo_[d] = g.domain_min[d]; domain_hi_[d] = g.domain_max[d]; }
    return;
  }
  Vec lo = P_.x[0], hi = P_.x[0];
  for (std::size_t i = 0; i < P_.owned; ++i) { lo = lo.cwiseMin(P_.x[i]); hi = hi.cwiseMax(P_.x[i]); }
  double size = 0;
  for (int d = 0; d < D; ++d) size = std::max(size, static_cast<double>(hi[d] - lo[d]));
  for (std::size_t i = 0; i < P_.owned; ++i) size = std::max(size, static_cast<double>(P_.h[i]));
  const double travel = scene_.t_end > 0 ? 2.0 * v0 * scene_.t_end : 0.0;
  const double margin = 100.0 * size + travel;
  for (int d = 0; d < D; ++d) { domain_lo_[d] = lo[d] - margin; domain_hi_[d] = hi[d] + margin; }
}

template <int D>
void Engine<D>::start() {
  if (started_) return;
  started_ = true;
  if (!scene_.output.dir.empty()) {
    const auto t0 = Clock::now();
    try {
      writer_ = std::make_unique<SnapshotWriter>(scene_.output.dir, scene_.output.name, D);
    } catch (const std::runtime_error& e) {
      throw OutputError(e.what());
    }
    add_time("output", seconds_since(t0));
  }
  std::visit([&](auto& in) { in.start(pipe_, *ctx_); }, integrator_);
  pair_evaluations_ += static_cast<long>(pairs_.size());
  dt_ = next_dt();
  dt_first_ = dt_;
  set_guards();
  check_state();
  call_hooks();
  write_snapshot();
  next_snapshot_ = scene_.output.snapshot_every;
  next_checkpoint_ = checkpoint_.every;
  last_checkpoint_wall_ = Clock::now();
}

template <int D>
void Engine<D>::one_step() {
  Real dt = dt_;
  if (scene_.t_end > 0 && t_ + dt > scene_.t_end) dt = scene_.t_end - t_;
  std::visit([&](auto& in) { in.step(pipe_, *ctx_, dt); }, integrator_);
  const long evaluations = scene_.integrator == IntegratorKind::Leapfrog ? 1 : 2;
  pair_evaluations_ += evaluations * static_cast<long>(pairs_.size());
  t_ += dt;
  ++step_;
  const auto t1 = Clock::now();
  dt_ = next_dt();
  check_state();
  add_time("time_step", seconds_since(t1));
  call_hooks();
  if (scene_.output.snapshot_every > 0 && t_ >= next_snapshot_ * (1 - 1e-12)) {
    write_snapshot();
    while (next_snapshot_ <= t_ * (1 + 1e-12)) next_snapshot_ += scene_.output.snapshot_every;
  }
  maybe_checkpoint();
}

template <int D>
void Engine<D>::call_hooks() {
  if (hooks_.empty()) return;
  const auto t0 = Clock::now();
  for (auto& h : hooks_)
    if (step_ % h.every == 0) h.fn(*this);
  add_time("lua_callbacks", seconds_since(t0));
}

template <int D>
void Engine<D>::write_snapshot() {
  if (!writer_) return;
  const auto t0 = Clock::now();
  // The writer asks for blocks of rows of each field (from several threads):
  // nothing is copied out of the particle arrays beyond one block.
  using Fill = std::function<void(std::size_t first, std::size_t count, double* out)>;
  std::vector<SnapshotWriter::FieldSpec> specs;
  std::vector<Fill> fills;
  auto vec = [&](const std::string& name, const std::vector<Vec>& v) {
    specs.push_back({name, D});
    fills.push_back([&v](std::size_t first, std::size_t count, double* out) {
      for (std::size_t i = first; i < first + count; ++i)
        for (int d = 0; d < D; ++d) *out++ = v[i][d];
    });
  };
  auto scal = [&](const std::string& name) {
    specs.push_back({name, 1});
    const ScalarGetter* g = &getter(name);
    fills.push_back([g](std::size_t first, std::size_t count, double* out) {
      for (std::size_t i = first; i < first + count; ++i) *out++ = (*g)(i);
    });
  };
  std::vector<std::string> want = scene_.output.fields;
  if (want.empty()) {
    want = {"x", "v", "a", "rho", "p", "e", "c", "m", "h", "body", "id", "sigma_xx"};
    if (P_.fields.strength) want.insert(want.end(), {"S", "eps_p", "von_mises"});
    if (P_.fields.viscosity) want.push_back("a_av");
  }
  if (std::find(want.begin(), want.end(), "x") == want.end()) want.insert(want.begin(), "x");
  for (const auto& w : want) {
    if (w == "x") vec("x", P_.x);
    else if (w == "v") vec("v", P_.v);
    else if (w == "a") vec("a", P_.a);
    else if (w == "a_av" && P_.fields.viscosity) vec("a_av", P_.a_av);
    else if (w == "S" && P_.fields.strength) {
      specs.push_back({"S", 9});
      fills.push_back([this](std::size_t first, std::size_t count, double* out) {
        for (std::size_t i = first; i < first + count; ++i)
          for (int a = 0; a < 3; ++a) for (int b = 0; b < 3; ++b) *out++ = P_.S[i](a, b);
      });
    } else if (getters_.count(w)) scal(w);
  }
  try {
    writer_->write(step_, t_, static_cast<long>(P_.owned), specs,
                   [&](std::size_t k, std::size_t first, std::size_t count, double* out) { fills[k](first, count, out); },
                   &series_);
  } catch (const std::runtime_error& e) {
    throw OutputError(e.what());
  }
  add_time("output", seconds_since(t0));
}

template <int D>
RunStats Engine<D>::run() {
  const auto t0 = Clock::now();
  ProgressLine progress(scene_.output.progress);
  start();
  std::string reason;
  try {
    for (;;) {
      if (!stop_reason_.empty()) { reason = stop_reason_; break; }
      if (scene_.t_end > 0 && t_ >= scene_.t_end * (1 - 1e-12)) { reason = "t_end"; break; }
      if (scene_.max_steps > 0 && step_ >= scene_.max_steps) { reason = scene_.max_steps_reason; break; }
      one_step();
      progress.update(t_, scene_.t_end, step_, dt_, seconds_since(t0));
    }
  } catch (const RunError&) {
    progress.finish();
    // Keep what the failed run shows: its last state as a final snapshot, the series so far.
    try { write_snapshot(); if (writer_) { writer_->write_series(series_); writer_->close(); } } catch (...) {}
    throw;
  }
  progress.finish();
  const auto t_out = Clock::now();
  if (scene_.output.snapshot_every <= 0 || t_ > 0) write_snapshot();
  if (writer_) {
    try {
      writer_->write_series(series_);
      writer_->close();
      write_series_csv(scene_.output.dir + "/" + scene_.output.name + "_series.csv", series_);
    } catch (const std::runtime_error& e) {
      throw OutputError(e.what());
    }
  }
  add_time("output", seconds_since(t_out));

  RunStats s;
  s.wall_time_s = seconds_since(t0);
  s.steps = step_;
  s.particles = static_cast<long>(P_.owned);
  s.particle_steps_per_second = s.wall_time_s > 0 ? double(step_) * double(P_.owned) / s.wall_time_s : 0;
  s.pair_interactions_per_second = s.wall_time_s > 0 ? double(pair_evaluations_) / s.wall_time_s : 0;
  s.t_final = t_;
  s.stop_reason = reason;
  s.threads = threads();
  s.neighbour_rebuilds = pairs_.rebuilds();
  s.pass_time_s = pipe_.times();
  for (const auto& [k, v] : extra_time_) s.pass_time_s[k] += v;
  double accounted = 0;
  for (const auto& [k, v] : s.pass_time_s) accounted += v;
  s.pass_time_s["integration_and_other"] = std::max(0.0, s.wall_time_s - accounted);
  return s;
}

template <int D>
void Engine<D>::advance(long n) {
  start();
  for (long k = 0; k < n; ++k) one_step();
}

// ---- StepView ----

template <int D>
std::pair<std::size_t, std::size_t> Engine<D>::range(const Selection& sel) const {
  std::size_t b0 = 0, b1 = P_.owned;
  if (sel.body >= 0) {
    if (static_cast<std::size_t>(sel.body) >= scene_.bodies.size())
      throw SceneError("body", "no body with index " + std::to_string(sel.body));
    b0 = body_begin_[sel.body];
    b1 = body_begin_[sel.body + 1];
  }
  const std::size_t first = b0 + static_cast<std::size_t>(std::max(0L, sel.first));
  std::size_t last = sel.count < 0 ? b1 : first + static_cast<std::size_t>(sel.count);
  if (first > b1 || last > b1)
    throw SceneError("first", "selection [" + std::to_string(sel.first) + ", +" + std::to_string(sel.count) +
                                  ") is outside the " + std::to_string(b1 - b0) + " particles selected");
  return {first, last};
}

template <int D>
const ScalarGetter& Engine<D>::getter(const std::string& field) const {
  auto it = getters_.find(field);
  if (it == getters_.end()) {
    std::string known;
    for (const auto& [k, v] : getters_) known += (known.empty() ? "" : ", ") + k;
    throw SceneError("field", "unknown field '" + field + "' (known here: " + known + ")");
  }
  return it->second;
}

template <int D>
double Engine<D>::kinetic_energy(int body) const {
  const auto [a, b] = range({body, 0, -1});
  double k = 0;
  for (std::size_t i = a; i < b; ++i) k += 0.5 * P_.m[i] * P_.v[i].squaredNorm();
  return k;
}

template <int D>
double Engine<D>::internal_energy(int body) const {
  const auto [a, b] = range({body, 0, -1});
  double u = 0;
  for (std::size_t i = a; i < b; ++i) u += P_.m[i] * P_.e[i];
  return u;
}

template <int D>
Vec3 Engine<D>::momentum(int body) const {
  const auto [a, b] = range({body, 0, -1});
  Vec p = Vec::Zero();
  for (std::size_t i = a; i < b; ++i) p += P_.m[i] * P_.v[i];
  Vec3 out{0, 0, 0};
  for (int d = 0; d < D; ++d) out[d] = p[d];
  return out;
}

template <int D>
Vec3 Engine<D>::contact_force(int body) const {
  if (body < 0 || static_cast<std::size_t>(body) >= body_force_.size())
    throw SceneError("body", "contact_force needs a body");
  Vec3 out{0, 0, 0};
  for (int d = 0; d < D; ++d) out[d] = body_force_[body][d];
  return out;
}

template <int D>
double Engine<D>::reduce(const std::string& field, Reduce op, const Selection& sel) const {
  const auto& g = getter(field);
  const auto [a, b] = range(sel);
  if (a == b) throw SceneError("field", "reduction of '" + field + "' over an empty selection");
  double acc = op == Reduce::Min ? std::numeric_limits<double>::infinity()
             : op == Reduce::Max ? -std::numeric_limits<double>::infinity() : 0.0;
  for (std::size_t i = a; i < b; ++i) {
    const double v = g(i);
    if (op == Reduce::Min) acc = std::min(acc, v);
    else if (op == Reduce::Max) acc = std::max(acc, v);
    else acc += v;
  }
  return op == Reduce::Mean ? acc / double(b - a) : acc;
}

template <int D>
std::vector<double> Engine<D>::values(const std::string& field, const Selection& sel) const {
  const auto& g = getter(field);
  const auto [a, b] = range(sel);
  std::vector<double> out;
  out.reserve(b - a);
  for (std::size_t i = a; i < b; ++i) out.push_back(g(i));
  return out;
}

template <int D>
long Engine<D>::particle_count(int body) const {
  const auto [a, b] = range({body, 0, -1});
  return static_cast<long>(b - a);
}

template <int D>
long Engine<D>::detached_particles(int body, double link) const {
  const auto [b0, b1] = range({body, 0, -1});
  // union-find over the body's pairs closer than link * dx_ij (dx = h / hdx)
  std::vector<long> parent(b1 - b0);
  for (std::size_t k = 0; k < parent.size(); ++k) parent[k] = static_cast<long>(k);
  auto find = [&](long a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  pairs_.for_each([&](std::size_t, const Pair<D>& pr) {
    const std::size_t i = pr.i, j = pr.j;
    if (i < b0 || i >= b1 || j < b0 || j >= b1) return;
    const Real reach = link * 0.5 * (P_.h[i] + P_.h[j]) / scene_.hdx;
    if (pr.xij.squaredNorm() > reach * reach) return;
    parent[find(static_cast<long>(i - b0))] = find(static_cast<long>(j - b0));
  });
  std::map<long, long> size;
  for (std::size_t k = 0; k < parent.size(); ++k) ++size[find(static_cast<long>(k))];
  long largest = 0;
  for (const auto& [root, n] : size) largest = std::max(largest, n);
  return static_cast<long>(parent.size()) - largest;
}

template <int D>
std::vector<std::pair<long, long>> Engine<D>::cut_contact_pairs() const {
  std::vector<std::pair<long, long>> out;
  out.reserve(cut_pairs_.size());
  for (const auto& [key, r2] : cut_pairs_) out.emplace_back(key.first, key.second);
  return out;
}

template <int D>
int Engine<D>::body_index(const std::string& name) const {
  for (std::size_t b = 0; b < scene_.bodies.size(); ++b)
    if (scene_.bodies[b].name == name) return static_cast<int>(b);
  std::string known;
  for (const auto& b : scene_.bodies) known += (known.empty() ? "" : ", ") + b.name;
  throw SceneError("body", "no body named '" + name + "' (bodies: " + known + ")");
}

template <int D>
void Engine<D>::record(const std::string& name, double value) {
  auto& s = series_[name];
  s.t.push_back(t_);
  s.value.push_back(value);
}

}  // namespace sphlua

#include "api/engine_checkpoint.hpp"
#include "api/engine_reorder.hpp"
