// What a deck run takes in (DeckConfig) and what it leaves behind for the
// summary (DeckRecord, public: sphlua/deck.hpp). Plain data shared by the
// runner, the host API, main and the tests.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <sphlua/deck.hpp>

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
  // How the host spells the two bounds, for the refusal messages.
  std::string particles_spelling = "--max-particles N";
  std::string memory_spelling = "--max-memory MB";
  bool stop_at_params = false;  // stop right after sph.params (--list-params): nothing else of the deck runs
  // What a host adds (Deck::function, Deck::on_step): sph.host.<name>, and
  // hooks installed on every simulation after the deck's own.
  std::vector<std::pair<std::string, HostFunction>> functions;
  std::vector<std::pair<long, StepHook>> hooks;
};

using sphlua::DeckRecord;
using sphlua::ParamValue;

}  // namespace sphlua::lua
