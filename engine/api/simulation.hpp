// The only surface the Lua layer and the tests see of the engine.
#pragma once
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "scene.hpp"

namespace sphlua {

// A scene the engine refuses; `option` names the deck option at fault.
struct SceneError : std::runtime_error {
  SceneError(std::string opt, const std::string& what)
      : std::runtime_error(what), option(std::move(opt)) {}
  std::string option;
};

// A run that failed numerically (NaN, collapsing dt): the diagnosis is the message.
struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The run's output could not be written (unwritable directory, disk full):
// the message names the file; earlier output stays readable.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Who wrote a checkpoint. A restart must present the same identity: the
// engine refuses a checkpoint of another deck or parameter set (and of
// another engine version, dimension or particle count) with CheckpointError.
struct CheckpointIdentity {
  std::string deck_hash;  // of the deck's source text
  std::string params;     // the parameter values after overrides, one "name=value" per line
};

// When and where checkpoints are written (io/checkpoint.hpp has the format).
struct CheckpointPolicy {
  double every = 0;       // simulated time between checkpoints; 0: none by simulated time
  double every_wall = 0;  // wall-clock seconds between checkpoints; 0: none by wall time
  int keep = 2;           // the newest `keep` checkpoint files are kept, older ones removed
  CheckpointIdentity id;
  // Bytes stored with each checkpoint and handed back by restore() (the deck's Lua values).
  std::function<std::string()> user_state;
};

// Which particles a reduction or a field read covers.
struct Selection {
  int body = -1;       // -1: all bodies
  long first = 0;      // 0-based index inside the body (or global when body = -1)
  long count = -1;     // -1: to the end
};

enum class Reduce { Min, Max, Sum, Mean };

// Read-only view of the state at the end of a step, handed to hooks.
class StepView {
 public:
  virtual ~StepView() = default;
  virtual double time() const = 0;
  virtual long step() const = 0;
  virtual double dt() const = 0;
  virtual double kinetic_energy(int body = -1) const = 0;
  virtual double internal_energy(int body = -1) const = 0;
  double total_energy(int body = -1) const { return kinetic_energy(body) + internal_energy(body); }
  virtual Vec3 momentum(int body = -1) const = 0;
  // Force on `body` from all other bodies, from the last force evaluation.
  virtual Vec3 contact_force(int body) const = 0;
  // Force on `body` (-1: all bodies) from the rigid plane `plane` (its index
  // in the scene, plane_index()), from the last force evaluation: the sum
  // over the body's pairs with the plane's mirror ghosts.
  virtual Vec3 wall_force(int plane, int body = -1) const = 0;
  // The heat rate [W] that AV makes on those pairs (0 with AV off).
  virtual double wall_av_power(int plane, int body = -1) const = 0;
  // Whether the plane acts on `body`: a compression-only wall while it is
  // in contact (boundaries/wall_contact.hpp), a bonded wall or a symmetry
  // plane always.
  virtual bool wall_contact(int plane, int body) const = 0;
  virtual int plane_index(const std::string& name) const = 0;  // throws SceneError if unknown
  virtual double reduce(const std::string& field, Reduce op, const Selection& sel = {}) const = 0;
  virtual std::vector<double> values(const std::string& field, const Selection& sel = {}) const = 0;
  // The names reduce() and values() accept in this scene ("x", "vx", "rho", "sigma_xx", ...).
  virtual std::vector<std::string> quantities() const = 0;
  virtual long particle_count(int body = -1) const = 0;
  // Particles of `body` outside its largest cluster, clusters linking
  // particles closer than `link` lattice spacings: 0 while the body is in
  // one piece; a fragmenting body (tensile instability, fracture) shows it.
  virtual long detached_particles(int body, double link = 2.0) const = 0;
  // The pairs of particles (i < j) of two bodies in contact that the
  // compression-only contact has cut: they do not interact (last force
  // evaluation; physics/continuity_pass.hpp). Empty without that contact.
  virtual std::vector<std::pair<long, long>> cut_contact_pairs() const = 0;
  virtual int body_index(const std::string& name) const = 0;  // throws SceneError if unknown
  // Appends to the time series `name` (time = the current time).
  virtual void record(const std::string& name, double value) = 0;
  virtual void stop(const std::string& reason) = 0;
};

using StepHook = std::function<void(StepView&)>;

struct Series {
  std::vector<double> t;
  std::vector<double> value;
};

// What a run did. Throughput and counters are this process's own: a run
// continued from a checkpoint counts the steps it ran itself, not those
// before the checkpoint; the cumulative_ figures add those (as far as the
// checkpoint knows them).
struct RunStats {
  double wall_time_s = 0;
  long steps = 0;                           // the step reached (counted from the run's start, through restarts)
  long steps_run = 0;                       // steps this process ran: steps - first_step
  long first_step = 0;                      // the checkpoint's step after a restart, else 0
  long particles = 0;
  double particle_steps_per_second = 0;     // steps_run x particles / wall_time_s
  double pair_interactions_per_second = 0;
  double t_final = 0;
  std::string stop_reason;                  // "t_end", "max_steps" ("steps" under --steps), "interrupted", or a hook's reason
  int threads = 1;                          // engine threads of the run
  long neighbour_rebuilds = 0;              // Verlet candidate rebuilds (the skin's trade: fewer, longer lists)
  long cumulative_neighbour_rebuilds = 0;   // since step 0: the checkpoint's count plus this process's
  double cumulative_wall_time_s = 0;        // the wall time up to the checkpoint plus this process's
  std::map<std::string, double> pass_time_s;
};

class Simulation {
 public:
  virtual ~Simulation() = default;

  // Validates the scene (throws SceneError naming the option) and builds the
  // pipeline of passes that the scene's effects call for.
  static std::unique_ptr<Simulation> create(SceneSpec scene);

  // Human-readable scene: bodies, materials, pipeline passes and terms.
  virtual std::string describe() const = 0;
  // Names of the passes in the pipeline, in execution order.
  virtual std::vector<std::string> passes() const = 0;
  // Names of the per-particle fields allocated for this scene.
  virtual std::vector<std::string> fields() const = 0;

  virtual void add_hook(long every, StepHook hook) = 0;
  // Runs to t_end, max_steps, or a hook's stop. Throws RunError on a numerical failure.
  virtual RunStats run() = 0;
  // The figures of the run so far (after run() returned or threw: where it
  // ended; stop_reason is left empty).
  virtual RunStats stats() const = 0;
  // A flag set asynchronously (a signal handler) to stop the run: run()
  // checks it between steps, finishes the step in progress, writes a
  // checkpoint if the run writes checkpoints (one more step: a checkpoint
  // needs the neighbour list rebuilt that step), the final snapshot and the
  // series, and returns with stop_reason "interrupted". nullptr: none.
  virtual void set_interrupt(const std::atomic<int>* flag) = 0;
  // Advances exactly n steps (tests).
  virtual void advance(long n) = 0;

  // Checkpoints are written to <output.dir>/checkpoints/<name>_<step>.ckpt
  // (needs an output directory). Call before run().
  virtual void set_checkpoints(CheckpointPolicy policy) = 0;
  // Before run(): continues from the checkpoint at `path`, which must carry
  // identity `id` and this scene's version, dimension and particle count
  // (CheckpointError otherwise, or for a damaged file). The output continues
  // after the checkpoint's last snapshot. Returns the policy's user_state bytes.
  virtual std::string restore(const std::string& path, const CheckpointIdentity& id) = 0;
  // Path of the newest checkpoint this run wrote ("" if none).
  virtual std::string last_checkpoint() const = 0;

  virtual StepView& state() = 0;
  virtual const std::map<std::string, Series>& series() const = 0;
};

const char* version();

// Heap the engine holds per particle at its peak (fields, pair list and
// scratch; measured by tests/unit/test_memory.cpp, which checks that this
// stays an upper estimate), for a scene of `dim` with smoothing length hdx
// dx and the Verlet skin `skin`: the part the pair list takes grows as the
// neighbour count, (hdx (1 + skin))^dim. Strength, AV and the correction
// included, the predictor-corrector's copies too: an estimate for refusing
// a scene before it is filled, not an accounting.
double bytes_per_particle(int dim, double hdx, double skin);

// One entry of the field list users see (sphlua --list-fields, docs/fields.md):
// a per-particle field of the engine's field table, or a quantity derived
// from the fields. Names are those of callbacks (s:max, s:values), of
// output.fields and of the snapshots.
struct FieldDescription {
  std::string name;
  bool stored = true;                // a particle array, or derived from them
  std::string storage;               // "scalar", "vector", "tensor D x D", "tensor 3 x 3"
  std::string units, meaning, effect;  // effect: the scene option that allocates it ("always" for every scene)
  std::vector<std::string> scalars;  // its scalar names in 3-D (1-D and 2-D: the components of their axes)
  std::vector<std::string> in_snapshots;  // what of it a snapshot holds when output.fields is not given
};
std::vector<FieldDescription> field_catalogue();

}  // namespace sphlua
