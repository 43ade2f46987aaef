// Engine<D> for one dimension, SPHLUA_DIM: this file is compiled once per
// dimension (engine/CMakeLists.txt). The scene's effects decide the fields
// and the pipeline once (pipeline/scene_effects.hpp, build_pipeline.hpp);
// the step loop advances the integrator, takes the time step, runs the
// guards, calls the hooks and writes the output.
#include "api/engine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "api/describe.hpp"
#include "core/suggest.hpp"
#include "boundaries/mirror_planes.hpp"
#include "diagnostics/reductions.hpp"
#include "integrators/time_step.hpp"
#include "io/progress.hpp"
#include "io/series_csv.hpp"
#include "io/snapshot_fields.hpp"
#include "io/snapshot_writer.hpp"
#include "parallel/threads.hpp"
#include "particles/particle_setup.hpp"
#include "pipeline/build_pipeline.hpp"

namespace sphlua {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

template <int D>
Engine<D>::Engine(SceneSpec scene) : scene_(std::move(scene)), fx_(scene_effects(scene_, D)) {
  if (scene_.integrator == IntegratorKind::PredictorCorrector) integrator_.template emplace<PredictorCorrector<D>>();
  fill_particles(P_, scene_, fx_.fields, body_begin_);
  body_force_.assign(scene_.bodies.size(), Vec::Zero());
  if (scene_.reorder_every < 0)
    throw SceneError("reorder_every", "reorder_every must be 0 (never reorder) or a number of steps >= 1");
  if (scene_.reorder_every > 0) reorder_particles();  // before any pass keeps an index
  BuiltPipeline<D> built = build_pipeline<D>(scene_, fx_, P_);
  pipe_ = std::move(built.pipe);
  mirror_ = std::move(built.mirror);
  pairs_.skin = scene_.neighbour_skin;
  pairs_.track_h = fx_.fields.variable_h;
  const int nb = static_cast<int>(scene_.bodies.size());
  body_pair_force_.assign(nb * nb, Vec::Zero());
  contact_closed_.assign(nb * nb, 0);
  ctx_ = std::make_unique<StepContext<D>>(StepContext<D>{P_, pairs_, active_, body_force_, body_pair_force_, contact_closed_, stress_weight_, 0.0});
  ctx_->bodies = nb;
  ctx_->cut_pairs = &cut_pairs_;
  ctx_->store = &pair_store_;
  if (scene_.reorder_every > 0) ctx_->reorder_point = [this] { maybe_reorder(); };
  if (mirror_) {
    walls_.resize(static_cast<int>(mirror_->planes()), nb);
    walls_.ghost_plane = &mirror_->source_planes();
    walls_.ghost_source = &mirror_->sources();
    ctx_->walls = &walls_;
  }
  getters_ = scalar_fields(P_);
  for (const auto& f : scene_.output.fields)
    if (!snapshot_field_known(P_, getters_, f))
      throw SceneError("output.fields", "unknown or unavailable output field '" + f + "' " +
                                            suggestion_in_groups(f, {{"this scene has", snapshot_field_choices(P_, getters_)}}) +
                                            "; sphlua --list-fields lists every field");
}

template <int D>
Engine<D>::~Engine() = default;

template <int D>
std::vector<std::string> Engine<D>::passes() const {
  std::vector<std::string> out;
  for (Stage s : kStages)
    for (const auto& p : pipe_.passes())
      if (p->stage() == s)
        for (const auto& name : p->names()) out.push_back(name);
  return out;
}

template <int D>
std::string Engine<D>::describe() const {
  SceneDescription d;
  d.scene = &scene_;
  d.dim = D;
  d.fields = P_.fields;
  bool sampled = false;
  for (std::size_t b = 0; b + 1 < body_begin_.size(); ++b) {
    const long held = static_cast<long>(body_begin_[b + 1] - body_begin_[b]);
    const long count = scene_.bodies[b].count;
    sampled = sampled || count >= 0;
    d.body_particles.push_back(count >= 0 ? count : held);
    d.particles += d.body_particles.back();
  }
  for (const auto& p : pipe_.passes()) d.passes.push_back({p->stage(), p->name(), p->terms()});
  d.allocated = P_.allocated();
  d.notes = fx_.notes;
  if (sampled)
    d.notes.push_back("the bodies were counted, not filled (each holds one sample particle): the checks of "
                      "particle positions (planes, the domain, bodies on top of each other) saw the samples only");
  return describe_scene(d);
}

template <int D>
void Engine<D>::add_hook(long every, StepHook hook) {
  if (every < 1) throw SceneError("every", "a hook's period must be at least 1 step");
  hooks_.push_back({every, std::move(hook)});
}

template <int D>
std::string Engine<D>::who(std::size_t i) const {
  const std::size_t b = static_cast<std::size_t>(P_.body[i]);
  return "particle " + std::to_string(i - body_begin_[b]) + " of body '" + scene_.bodies[b].name + "'";
}

template <int D>
void Engine<D>::check_state() const {
  guards_.check(scene_, P_, step_, t_, dt_, [this](std::size_t i) { return who(i); });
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
  dt_ = next_time_step(scene_, P_);
  guards_.set(scene_, P_, dt_);
  check_state();
  record_wall_forces();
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
  dt_ = next_time_step(scene_, P_);
  check_state();
  add_time("time_step", seconds_since(t1));
  record_wall_forces();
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

// Every step, the normal force each plane exerts (on all bodies, and on
// each when there are several): the series wall_force.<plane>[.<body>].
template <int D>
void Engine<D>::record_wall_forces() {
  if (!mirror_) return;
  const int nb = walls_.bodies;
  for (int pl = 0; pl < walls_.planes; ++pl) {
    const Vec& n = mirror_->plane(pl).n;
    const std::string base = "wall_force." + scene_.planes[pl].name;
    Real total = 0;
    for (int b = 0; b < nb; ++b) {
      const Real f = walls_.force[pl * nb + b].dot(n);
      total += f;
      if (nb > 1) append(base + "." + scene_.bodies[b].name, f);
    }
    append(base, total);
  }
}

template <int D>
void Engine<D>::write_snapshot() {
  if (!writer_) return;
  last_snapshot_step_ = step_;  // also if it fails: the output error ends the run
  const auto t0 = Clock::now();
  const SnapshotFields<D> f = snapshot_fields(P_, getters_, snapshot_field_names(P_, getters_, scene_.output.fields));
  try {
    writer_->write(step_, t_, static_cast<long>(P_.owned), f.specs,
                   [&](std::size_t k, std::size_t first, std::size_t count, double* out) { f.fills[k](first, count, out); },
                   &series_);
  } catch (const std::runtime_error& e) {
    throw OutputError(e.what());
  }
  add_time("output", seconds_since(t0));
}

template <int D>
RunStats Engine<D>::run() {
  run_t0_ = Clock::now();
  timing_ = true;
  run_wall_ = -1;
  // The wall time stops where the run does, however it ends.
  struct StopClock {
    Engine& e;
    ~StopClock() { e.run_wall_ = seconds_since(e.run_t0_); }
  } stop_clock{*this};
  ProgressLine progress(scene_.output.progress);
  start();
  std::string reason;
  try {
    for (;;) {
      if (!stop_reason_.empty()) { reason = stop_reason_; break; }
      if (scene_.t_end > 0 && t_ >= scene_.t_end * (1 - 1e-12)) { reason = "t_end"; break; }
      if (scene_.max_steps > 0 && step_ >= scene_.max_steps) { reason = scene_.max_steps_reason; break; }
      if (interrupted()) {
        finish_interrupted();
        reason = "interrupted";
        break;
      }
      one_step();
      progress.update(t_, scene_.t_end, step_, dt_, seconds_since(run_t0_));
    }
  } catch (const RunError&) {
    progress.finish();
    // Keep what the failed run shows: its last state as a final snapshot, the series so far.
    try {
      if (last_snapshot_step_ != step_) write_snapshot();
      if (writer_) { writer_->write_series(series_); writer_->close(); }
    } catch (...) {}
    throw;
  }
  progress.finish();
  const auto t_out = Clock::now();
  if ((scene_.output.snapshot_every <= 0 || t_ > 0) && last_snapshot_step_ != step_) write_snapshot();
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
  run_wall_ = seconds_since(run_t0_);
  last_reason_ = reason;
  return stats();
}

// SIGINT or SIGTERM: the step in progress has ended. A checkpoint needs the
// neighbour list rebuilt in its step (maybe_checkpoint), so a run that
// writes checkpoints takes one more step and writes one there; run() then
// writes the final snapshot and the series as at any end.
template <int D>
void Engine<D>::finish_interrupted() {
  if (checkpoint_.every <= 0 && checkpoint_.every_wall <= 0) return;
  if (!checkpoint_pending_) {
    checkpoint_pending_ = true;
    pairs_.force_rebuild = true;
  }
  one_step();  // its maybe_checkpoint() writes the pending checkpoint
}

template <int D>
RunStats Engine<D>::stats() const {
  RunStats s;
  s.wall_time_s = run_wall_ >= 0 ? run_wall_ : timing_ ? seconds_since(run_t0_) : 0.0;
  s.steps = step_;
  s.first_step = first_step_;
  s.steps_run = step_ - first_step_;
  s.particles = static_cast<long>(P_.owned);
  s.particle_steps_per_second = s.wall_time_s > 0 ? double(s.steps_run) * double(P_.owned) / s.wall_time_s : 0;
  s.pair_interactions_per_second =
      s.wall_time_s > 0 ? double(pair_evaluations_ - first_pair_evaluations_) / s.wall_time_s : 0;
  s.t_final = t_;
  s.stop_reason = run_wall_ >= 0 ? last_reason_ : std::string();
  s.threads = threads();
  s.neighbour_rebuilds = pairs_.rebuilds();
  s.cumulative_neighbour_rebuilds = rebuilds_before_ + pairs_.rebuilds();
  s.cumulative_wall_time_s = wall_before_ + s.wall_time_s;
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
  if (it != getters_.end()) return it->second;
  // A vector or tensor field by its own name: its components are the scalars.
  std::vector<std::string> components;
  visit_field_info(P_, [&](const FieldInfo& info, const auto&) {
    if (field == info.name) components = component_names(info, D);
  });
  if (!components.empty())
    throw SceneError("field", "field '" + field + "' is not a scalar: take one of its components (" + join(components) +
                                  ")");
  throw SceneError("field", "unknown field '" + field + "' " + suggestion_in_groups(field, {{"this scene has", quantities()}}));
}

template <int D>
double Engine<D>::kinetic_energy(int body) const {
  const auto [a, b] = range({body, 0, -1});
  return sphlua::kinetic_energy(P_, a, b);
}

template <int D>
double Engine<D>::internal_energy(int body) const {
  const auto [a, b] = range({body, 0, -1});
  return sphlua::internal_energy(P_, a, b);
}

template <int D>
Vec3 Engine<D>::momentum(int body) const {
  const auto [a, b] = range({body, 0, -1});
  return sphlua::momentum(P_, a, b);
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
int Engine<D>::plane_index(const std::string& name) const {
  for (std::size_t k = 0; k < scene_.planes.size(); ++k)
    if (scene_.planes[k].name == name) return static_cast<int>(k);
  std::string known;
  for (const auto& p : scene_.planes) known += (known.empty() ? "" : ", ") + p.name;
  throw SceneError("plane", "no plane named '" + name + "' (" + (known.empty() ? "the scene has none" : "planes: " + known) + ")");
}

template <int D>
Vec3 Engine<D>::wall_force(int plane, int body) const {
  if (plane < 0 || plane >= walls_.planes) throw SceneError("plane", "no plane with index " + std::to_string(plane));
  if (body >= walls_.bodies) throw SceneError("body", "no body with index " + std::to_string(body));
  Vec f = Vec::Zero();
  for (int b = 0; b < walls_.bodies; ++b)
    if (body < 0 || b == body) f += walls_.force[plane * walls_.bodies + b];
  Vec3 out{0, 0, 0};
  for (int d = 0; d < D; ++d) out[d] = f[d];
  return out;
}

template <int D>
double Engine<D>::wall_av_power(int plane, int body) const {
  if (plane < 0 || plane >= walls_.planes) throw SceneError("plane", "no plane with index " + std::to_string(plane));
  if (body >= walls_.bodies) throw SceneError("body", "no body with index " + std::to_string(body));
  double w = 0;
  for (int b = 0; b < walls_.bodies; ++b)
    if (body < 0 || b == body) w += walls_.av_power[plane * walls_.bodies + b];
  return w;
}

template <int D>
bool Engine<D>::wall_contact(int plane, int body) const {
  if (plane < 0 || plane >= walls_.planes) throw SceneError("plane", "no plane with index " + std::to_string(plane));
  if (body < 0 || body >= walls_.bodies) throw SceneError("body", "wall_contact needs a body");
  if (scene_.planes[plane].kind != PlaneKind::Wall) return true;
  return walls_.closed[plane * walls_.bodies + body] != 0;
}

template <int D>
double Engine<D>::reduce(const std::string& field, Reduce op, const Selection& sel) const {
  const auto& g = getter(field);
  const auto [a, b] = range(sel);
  if (a == b) throw SceneError("field", "reduction of '" + field + "' over an empty selection");
  return reduce_field(g, op, a, b);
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
  return sphlua::detached_particles(P_, pairs_, b0, b1, link, scene_.hdx);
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
  if (mirror_ && name.rfind("wall_force.", 0) == 0)
    throw SceneError("record", "series '" + name + "': names starting with 'wall_force.' are the engine's own "
                               "(the force of each plane, recorded every step)");
  append(name, value);
}

template <int D>
void Engine<D>::append(const std::string& name, double value) {
  auto& s = series_[name];
  s.t.push_back(t_);
  s.value.push_back(value);
}

}  // namespace sphlua

#include "api/engine_checkpoint.hpp"
#include "api/engine_reorder.hpp"

namespace sphlua {
template class Engine<SPHLUA_DIM>;
}  // namespace sphlua
