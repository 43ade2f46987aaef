// What a deck run takes in (DeckConfig) and what it leaves behind for the
// summary (DeckRecord). Plain data shared by the runner, main and the tests.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "api/simulation.hpp"
#include "errors.hpp"

namespace sphlua::lua {

// Bounds and switch of the sandbox for untrusted decks (sandbox.hpp).
struct SandboxConfig {
  bool enabled = false;                        // --sandbox, or the deck's "-- sphlua: sandbox" line
  long long instructions = 1'000'000'000;      // per callback and for the top level (--sandbox-instructions)
  double memory_mb = 1024;                     // the deck's Lua heap (--sandbox-memory)
  double particles = 1e7;                      // per body (--sandbox-particles)
};

struct DeckConfig {
  std::string path;                                         // as given: messages quote it
  std::vector<std::pair<std::string, std::string>> overrides;  // name=value, command-line order
  std::string out_dir;                                      // empty: the engine writes no files
  bool dry_run = false;                                     // stop at sim:run() after describe()
  bool progress = false;                                    // force output.progress on
  long steps = 0;                                           // > 0: --steps, overrides t_end and max_steps
  SandboxConfig sandbox;
  std::string source;  // the deck's text if given here (fuzzer); else read from `path`
  std::string restart;                                      // checkpoint to continue the deck's first run from
  // Bounds of an ordinary run (resources.hpp): the deck's bodies are
  // estimated before they are filled and refused above them. 0: not given
  // (the memory bound then defaults to a share of the machine's memory).
  double max_particles = 0;                                 // --max-particles
  double max_memory_mb = 0;                                 // --max-memory
};

// A parameter's value keeps the type of its default (integers stay integers).
using ParamValue = std::variant<bool, long long, double, std::string>;

struct DeckRecord {
  std::string deck;
  std::map<std::string, ParamValue> parameters;  // after overrides
  std::map<std::string, double> metrics;         // sim:report(name, value)
  bool run_attempted = false;                    // a sim:run() reached the engine
  bool running = false;                          // a run is in progress (the summary says "running")
  std::optional<RunStats> stats;                 // of the last run: complete, or where it stopped
  long failed_step = -1;                         // >= 0: the step at which the last run failed
  std::string run_error;                         // why the last attempted run failed
  std::string deck_error;                        // why the deck failed (possibly after its run)
  std::optional<ErrorKind> failure;              // how the deck failed (status_name), if it did
  std::string internal_error;                    // a failure of sphlua itself (exit 1, status "internal_error")
  bool sandboxed = false;                        // the deck ran in the sandbox
};

}  // namespace sphlua::lua
