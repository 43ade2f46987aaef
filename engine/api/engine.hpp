// Engine<D>: the Simulation for one compile-time dimension, a coordinator.
// It owns the particles, the pair list, the pipeline built for the scene
// (pipeline/build_pipeline.cpp), the integrator, the guards
// (diagnostics/guards.hpp), the hooks and the output, and runs the step
// loop (api/engine.cpp, compiled once per dimension). Checkpoints:
// api/engine_checkpoint.hpp; reordering: api/engine_reorder.hpp.
#pragma once
#include <chrono>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "api/simulation.hpp"
#include "diagnostics/field_access.hpp"
#include "diagnostics/guards.hpp"
#include "integrators/leapfrog.hpp"
#include "integrators/predictor_corrector.hpp"
#include "pipeline/pass.hpp"
#include "pipeline/scene_effects.hpp"

namespace sphlua {

class SnapshotWriter;
class CheckpointWriter;
class CheckpointReader;
template <int D>
class MirrorGhosts;

template <int D>
class Engine final : public Simulation, private StepView {
 public:
  using Vec = typename Dim<D>::Vec;

  explicit Engine(SceneSpec scene);
  ~Engine() override;

  std::string describe() const override;
  std::vector<std::string> passes() const override;
  std::vector<std::string> fields() const override { return P_.allocated(); }
  void add_hook(long every, StepHook hook) override;
  RunStats run() override;
  RunStats stats() const override;
  void set_interrupt(const std::atomic<int>* flag) override { interrupt_ = flag; }
  void advance(long n) override;
  void set_checkpoints(CheckpointPolicy policy) override;
  std::string restore(const std::string& path, const CheckpointIdentity& id) override;
  std::string last_checkpoint() const override { return last_checkpoint_; }
  StepView& state() override { return *this; }
  const std::map<std::string, Series>& series() const override { return series_; }

 private:
  // StepView
  double time() const override { return t_; }
  long step() const override { return step_; }
  double dt() const override { return dt_; }
  double kinetic_energy(int body) const override;
  double internal_energy(int body) const override;
  Vec3 momentum(int body) const override;
  Vec3 contact_force(int body) const override;
  Vec3 wall_force(int plane, int body) const override;
  double wall_av_power(int plane, int body) const override;
  bool wall_contact(int plane, int body) const override;
  int plane_index(const std::string& name) const override;
  double reduce(const std::string& field, Reduce op, const Selection& sel) const override;
  std::vector<double> values(const std::string& field, const Selection& sel) const override;
  std::vector<std::string> quantities() const override {
    std::vector<std::string> names;
    for (const auto& entry : getters_) names.push_back(entry.first);
    return names;
  }
  long particle_count(int body) const override;
  long detached_particles(int body, double link) const override;
  std::vector<std::pair<long, long>> cut_contact_pairs() const override;
  int body_index(const std::string& name) const override;
  void record(const std::string& name, double value) override;
  void stop(const std::string& reason) override { stop_reason_ = reason; }

  void start();
  void one_step();
  bool interrupted() const { return interrupt_ && interrupt_->load(std::memory_order_relaxed) != 0; }
  void finish_interrupted();
  void check_state() const;
  std::string who(std::size_t i) const;  // "particle k of body 'name'"
  // Checkpoints (api/engine_checkpoint.hpp): the whole state between two steps.
  void maybe_checkpoint();
  void write_checkpoint();
  void save_state(CheckpointWriter& w) const;
  void load_state(const CheckpointReader& r);
  // Space-filling-curve reordering (api/engine_reorder.hpp).
  void maybe_reorder();
  void reorder_particles();
  void call_hooks();
  void record_wall_forces();
  void append(const std::string& name, double value);  // to a series, no name check
  void write_snapshot();
  std::pair<std::size_t, std::size_t> range(const Selection& sel) const;
  const ScalarGetter& getter(const std::string& field) const;
  void add_time(const std::string& what, double seconds) { extra_time_[what] += seconds; }

  SceneSpec scene_;
  SceneEffects fx_;
  Particles<D> P_;
  PairList<D> pairs_;
  std::vector<unsigned char> active_;
  std::vector<Vec> body_force_;
  std::vector<typename Dim<D>::Mat> stress_weight_;  // scratch of the work and momentum passes
  PairStore<D> pair_store_;  // per-slot values between pair passes (the "store" policy); not state
  std::vector<Vec> body_pair_force_;
  std::vector<unsigned char> contact_closed_;
  CutPairs cut_pairs_;  // inter-body pairs the contact has cut (pass.hpp)
  std::vector<std::size_t> body_begin_;  // particles of body b: [body_begin_[b], body_begin_[b+1])
  Pipeline<D> pipe_;
  std::variant<Leapfrog<D>, PredictorCorrector<D>> integrator_;
  std::unique_ptr<StepContext<D>> ctx_;
  std::map<std::string, ScalarGetter> getters_;
  std::shared_ptr<MirrorGhosts<D>> mirror_;  // null without planes; its ghost sources are state
  WallState<D> walls_;                       // the planes' forces and contact state (none without planes)

  struct Hook { long every; StepHook fn; };
  std::vector<Hook> hooks_;
  std::map<std::string, Series> series_;
  std::map<std::string, double> extra_time_;

  std::unique_ptr<SnapshotWriter> writer_;
  double next_snapshot_ = 0.0;
  double t_ = 0.0, dt_ = 0.0;
  long step_ = 0;
  long pair_evaluations_ = 0;
  bool started_ = false;
  std::string stop_reason_;
  long last_snapshot_step_ = -1;  // the step of the newest snapshot (the final one is not written twice)
  const std::atomic<int>* interrupt_ = nullptr;

  // This process's share of the run (a restart continues from a checkpoint):
  // where it started, and the checkpoint's cumulative counters.
  long first_step_ = 0;
  long first_pair_evaluations_ = 0;
  long rebuilds_before_ = 0;
  double wall_before_ = 0;
  std::chrono::steady_clock::time_point run_t0_;
  bool timing_ = false;     // run() has started its clock
  double run_wall_ = -1;    // >= 0: the wall time of the ended run()
  std::string last_reason_;

  Guards<D> guards_;  // set at start

  CheckpointPolicy checkpoint_;
  double next_checkpoint_ = 0;  // simulated time
  bool checkpoint_pending_ = false;  // due: written after the next step, which rebuilds the neighbour list
  long reorders_ = 0;  // reorders so far (the constructor's included)
  std::chrono::steady_clock::time_point last_checkpoint_wall_;
  std::string last_checkpoint_;
};

}  // namespace sphlua
