// Decks run in process: what the sphlua executable does, as a library
// (docs/embedding.md). A Deck is a recipe: the deck file, its parameters, the
// run's options, and what the host adds (Lua functions the deck may call,
// callbacks at the end of steps). run() executes it in a Lua state of its own
// and returns what the deck reported, the series it recorded and the final
// state of its simulations. Runs share nothing: one Deck may run many times,
// and decks may run side by side on different threads.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <sphlua/api/simulation.hpp>

namespace sphlua {

// How a deck failed; each kind is also the exit code of the sphlua executable.
enum class DeckErrorKind {
  Usage,    // the deck or a name=value argument is unusable (exit 2)
  Syntax,   // the deck does not compile (exit 2)
  Option,   // a bad option, argument or value, caught before anything ran (exit 2)
  Script,   // a runtime error of the deck's Lua code, callbacks included (exit 1)
  Run,      // the engine failed numerically: a stability guard stopped it (exit 3)
  Sandbox,  // the sandbox refused a call or a bound was exceeded (exit 4)
  Output,   // the run's output could not be written (exit 5)
  Interrupted,  // SIGINT or SIGTERM stopped the deck (exit 6); only the executable installs the handlers
};

struct DeckResult;

// The message is the one the executable prints: it starts with the deck's
// file:line and names the function and what is wrong.
class DeckError : public std::runtime_error {
 public:
  DeckError(DeckErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  DeckErrorKind kind() const noexcept { return kind_; }
  int exit_code() const noexcept;
  // What the deck had declared and reported before it failed (parameters,
  // metrics, a completed run's stats and simulations) when Deck::run threw
  // this; null otherwise.
  const DeckResult* partial() const noexcept { return partial_.get(); }
  void set_partial(std::shared_ptr<const DeckResult> partial) { partial_ = std::move(partial); }

 private:
  DeckErrorKind kind_;
  std::shared_ptr<const DeckResult> partial_;
};

// A failure of sphlua itself while a deck ran (std::bad_alloc, a bug), not
// of the deck: what() is "sphlua: internal error: " and the cause, which
// std::rethrow_if_nested(error) rethrows; partial() as for DeckError (its
// internal_error set: the summary's status "internal_error").
class DeckInternalError : public std::runtime_error {
 public:
  explicit DeckInternalError(const std::string& message, std::shared_ptr<const DeckResult> partial = {})
      : std::runtime_error(message), partial_(std::move(partial)) {}
  const DeckResult* partial() const noexcept { return partial_.get(); }

 private:
  std::shared_ptr<const DeckResult> partial_;
};

// One type per kind, for hosts that catch what they handle.
template <DeckErrorKind K>
struct DeckErrorOf : DeckError {
  explicit DeckErrorOf(const std::string& message) : DeckError(K, message) {}
};
using DeckUsageError = DeckErrorOf<DeckErrorKind::Usage>;
using DeckSyntaxError = DeckErrorOf<DeckErrorKind::Syntax>;
using DeckOptionError = DeckErrorOf<DeckErrorKind::Option>;
using DeckScriptError = DeckErrorOf<DeckErrorKind::Script>;
using DeckRunError = DeckErrorOf<DeckErrorKind::Run>;
using DeckSandboxError = DeckErrorOf<DeckErrorKind::Sandbox>;
using DeckOutputError = DeckErrorOf<DeckErrorKind::Output>;
using DeckInterruptedError = DeckErrorOf<DeckErrorKind::Interrupted>;

// A parameter's value keeps the type of its default in sph.params (an integer stays an integer).
using ParamValue = std::variant<bool, long long, double, std::string>;

// Bounds of the sandbox for untrusted decks (the executable's --sandbox options).
struct SandboxLimits {
  long long instructions = 1'000'000'000;  // Lua instructions per callback and for the top level
  double memory_mb = 1024;                 // the deck's Lua heap
  double particles = 1e7;                  // per body
};

// The values a host function exchanges with the deck: nil, a boolean, an
// integer, a float, a string, or an array of numbers (a Lua sequence).
using HostValue = std::variant<std::monostate, bool, long long, double, std::string, std::vector<double>>;
// Called as sph.host.<name>(...) by the deck. An exception it throws is a Lua
// error in the deck ("file:line: sph.host.<name>: what"), which the deck may pcall.
using HostFunction = std::function<std::vector<HostValue>(const std::vector<HostValue>& args)>;

// What a deck declared and reported, and how its runs went: the content of
// the executable's summary.json.
struct DeckRecord {
  std::string deck;
  std::map<std::string, ParamValue> parameters;  // after the overrides
  std::map<std::string, double> metrics;         // sim:report(name, value)
  std::vector<std::string> warnings;             // "deck.lua:5: warning: ...": values accepted that look wrong (a unit slip)
  bool run_attempted = false;                    // a sim:run() reached the engine
  bool running = false;                          // a run is in progress (the summary says "running"); false once run() returns
  std::optional<RunStats> stats;                 // of the last run: complete, or where it stopped
  long failed_step = -1;                         // >= 0: the step at which the last run failed
  std::string run_error;                         // why the last attempted run failed
  std::string deck_error;                        // why the deck failed (possibly after its run)
  std::optional<DeckErrorKind> failure;          // how the deck failed, if it did (the summary's "status")
  std::string internal_error;                    // a failure of sphlua itself (status "internal_error")
  bool sandboxed = false;                        // the deck ran in the sandbox
};

// One sph.simulation of the deck that reached sim:run(), with its engine: the
// final state stays readable as long as the result (or a copy) lives.
class SimulationResult {
 public:
  SimulationResult(std::string name, std::optional<RunStats> stats, std::shared_ptr<Simulation> engine)
      : name_(std::move(name)), stats_(std::move(stats)), engine_(std::move(engine)) {}

  const std::string& name() const { return name_; }
  // Null for a simulation whose run did not complete (dry run, failure).
  const RunStats* stats() const { return stats_ ? &*stats_ : nullptr; }
  // Every series the deck's callbacks (and the host's) recorded.
  const std::map<std::string, Series>& series() const { return engine_->series(); }
  // One series; std::out_of_range naming the recorded ones if there is none of that name.
  const Series& series(const std::string& name) const;
  // The final state: energies, momenta, reductions, the values of a field.
  const StepView& state() const { return engine_->state(); }
  // The fields state().values() can read here ("x", "vx", "rho", "sigma_xx", ...).
  std::vector<std::string> fields() const { return engine_->state().quantities(); }
  std::vector<double> field(const std::string& name, const Selection& selection = {}) const {
    return engine_->state().values(name, selection);
  }
  std::string describe() const { return engine_->describe(); }

 private:
  std::string name_;
  std::optional<RunStats> stats_;
  std::shared_ptr<Simulation> engine_;
};

struct DeckResult : DeckRecord {
  std::vector<SimulationResult> simulations;  // in the order the deck ran them
  std::string printed;                        // what the binding printed (the --dry-run description)

  // A metric the deck reported; std::out_of_range naming the reported ones if there is none of that name.
  double metric(const std::string& name) const;
  // The simulation of that name; "" is the last one that ran. std::out_of_range if there is none.
  const SimulationResult& simulation(const std::string& name = "") const;
  // summary.json and the short summary the executable prints.
  std::string summary_json() const;
  std::string summary_text() const;
  // {"deck": ..., "parameters": {"n": {"type": "integer", "default": 10}, ...}}
  std::string parameters_json() const;
  // Writes summary_json() to `file` atomically (std::runtime_error if it cannot).
  void write_summary(const std::string& file) const;
};

class Deck {
 public:
  // A deck file; messages quote `path` as given.
  explicit Deck(std::string path) : path_(std::move(path)) {}
  // A deck given as text; `name` is its file name in messages ("sweep.lua:12: ...").
  static Deck from_source(std::string source, std::string name = "deck.lua");

  // Overrides a parameter of sph.params, converted to its default's type as
  // on the command line (a later set of the same name replaces it).
  Deck& set(const std::string& name, std::string value);
  Deck& set(const std::string& name, const char* value) { return set(name, std::string(value)); }
  Deck& set(const std::string& name, double value);
  Deck& set(const std::string& name, bool value);
  template <class Int, std::enable_if_t<std::is_integral_v<Int> && !std::is_same_v<Int, bool>, int> = 0>
  Deck& set(const std::string& name, Int value) {
    return set(name, std::to_string(value));
  }
  // name=value texts as the executable takes them (a name given twice is an error).
  Deck& arguments(const std::vector<std::string>& name_value);

  // The directory the engine writes its files to (created); "" (the default): no files.
  Deck& output(std::string dir) { out_dir_ = std::move(dir); return *this; }
  // > 0: stop each run after this many steps, whatever the deck's t_end (the executable's --steps).
  Deck& steps(long n) { steps_ = n; return *this; }
  // Build the scene and stop at the first sim:run(): DeckResult::printed has the description.
  Deck& dry_run(bool on = true) { dry_run_ = on; return *this; }
  // Stop right after sph.params, running nothing else of the deck: DeckResult::parameters
  // holds what it declares (the executable's --list-params).
  Deck& parameters_only(bool on = true) { parameters_only_ = on; return *this; }
  Deck& progress(bool on = true) { progress_ = on; return *this; }
  // Engine threads of this run's calling thread (0, the default: as set, or OMP_NUM_THREADS).
  Deck& threads(int n) { threads_ = n; return *this; }
  // Runs the deck in the sandbox (a deck whose first line asks for it always is).
  Deck& sandbox(SandboxLimits limits = {}) { sandbox_ = limits; return *this; }
  // Continue the deck's first run from a checkpoint (same deck, parameters and output directory).
  Deck& restart(std::string checkpoint) { restart_ = std::move(checkpoint); return *this; }
  // Bounds checked before each body is filled, from its estimated particle
  // count and the engine's memory for it, summed over the deck's bodies (the
  // executable's --max-particles, --max-memory): a body above one is refused
  // with a DeckOptionError naming the estimate. 0 (the default): not given;
  // without either, the memory bound is half of the machine's memory.
  Deck& max_particles(double n) { max_particles_ = n; return *this; }
  Deck& max_memory(double megabytes) { max_memory_mb_ = megabytes; return *this; }
  // How this host lets its user raise the bounds, as the refusal message
  // should say it (default "Deck::max_particles(N)" and "Deck::max_memory(MB)";
  // the executable says "--max-particles N" and "--max-memory MB").
  Deck& bound_spelling(std::string particles, std::string memory) {
    particles_spelling_ = std::move(particles);
    memory_spelling_ = std::move(memory);
    return *this;
  }

  // sph.host.<name>(...) in the deck.
  Deck& function(const std::string& name, HostFunction f);
  // Called at the end of every `every`-th step of every simulation the deck
  // runs, after the deck's own callbacks; it may record() series and stop()
  // the run. An exception it throws ends the run and leaves run() as it is.
  Deck& on_step(long every, StepHook hook);

  // Runs the deck. Throws the DeckError of the failure's kind, what a host
  // callback threw, or DeckInternalError.
  DeckResult run() const;

 private:
  std::string path_;
  std::string source_;
  std::vector<std::pair<std::string, std::string>> overrides_;
  std::string usage_error_;  // a malformed name=value argument, reported by run()
  std::string out_dir_;
  long steps_ = 0;
  bool dry_run_ = false;
  bool parameters_only_ = false;
  bool progress_ = false;
  int threads_ = 0;
  std::optional<SandboxLimits> sandbox_;
  std::string restart_;
  double max_particles_ = 0;
  double max_memory_mb_ = 0;
  std::string particles_spelling_ = "Deck::max_particles(N)";
  std::string memory_spelling_ = "Deck::max_memory(MB)";
  std::vector<std::pair<std::string, HostFunction>> functions_;
  std::vector<std::pair<long, StepHook>> hooks_;
};

}  // namespace sphlua
