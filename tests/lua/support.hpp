// Support for the Lua-layer tests: run the sphlua executable as a user would,
// or run a deck in process through DeckRunner.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "deck_runner.hpp"

namespace test {

struct ExeResult {
  int status = -1;  // exit code
  std::string out;
  std::string err;
};

// Runs `sphlua <args>` from the source directory (so decks/... paths work and
// appear as given in messages). `args` is passed to the shell as is.
ExeResult run_sphlua(const std::string& args);

// A fresh, empty directory under the system's temporary directory.
std::filesystem::path scratch_dir(const std::string& name);

std::string read_file(const std::filesystem::path& file);
std::filesystem::path write_file(const std::filesystem::path& file, const std::string& text);

struct DeckOutcome {
  bool ok = false;
  sphlua::lua::ErrorKind kind = sphlua::lua::ErrorKind::Script;
  std::string message;  // the DeckError's message when !ok
  std::string out;      // what the binding printed (dry-run description)
  sphlua::lua::DeckRecord record;
};

struct DeckOptions {
  std::vector<std::pair<std::string, std::string>> overrides;
  bool dry_run = false;
  std::string out_dir;  // empty: the engine writes nothing
  sphlua::lua::SandboxConfig sandbox;
  double max_particles = 0;  // --max-particles (0: not given)
  double max_memory_mb = 0;  // --max-memory (0: not given)
};

inline DeckOptions with(std::vector<std::pair<std::string, std::string>> overrides) {
  DeckOptions o;
  o.overrides = std::move(overrides);
  return o;
}

// Runs a deck file; a relative path is taken from the source directory.
DeckOutcome run_deck(const std::string& path, const DeckOptions& options = {});

// Writes `text` to <scratch>/<name> and runs it.
DeckOutcome run_text(const std::string& name, const std::string& text, const DeckOptions& options = {});

// Checks that the deck failed with an error of `kind` and returns its
// message, for the test to check what it names.
std::string failure(const DeckOutcome& o, sphlua::lua::ErrorKind kind = sphlua::lua::ErrorKind::Option);

// A material and a 1-D simulation with one small bar, for decks that test
// something else: defines locals `al`, `sim`, `bar`.
extern const char* const bar_1d;

}  // namespace test
