// libFuzzer target for the deck option parsing: the input is a whole deck's
// text, run in --dry-run mode (the run stops at sim:run() after the engine has
// validated the scene) inside the sandbox, with small instruction, memory and
// particle bounds so that no input can hang the fuzzer or fill its memory.
// Every failure a deck can cause must end as a DeckError; anything else
// (another exception, a crash, a sanitizer report) is a bug.
//
//   build/fuzz_deck -dict=tests/fuzz/deck.dict -close_fd_mask=1 tests/fuzz/corpus/deck
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>

#include "deck_runner.hpp"

namespace {

// An empty folder for the fake deck path: the sandbox reads only there.
std::string deck_path() {
  static const std::string path = [] {
    const auto dir = std::filesystem::temp_directory_path() / "sphlua-fuzz-deck";
    std::filesystem::create_directories(dir);
    return (dir / "fuzz.lua").string();
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return -1;  // small decks only: longer ones add nothing the mutator can't reach
  sphlua::lua::DeckConfig cfg;
  cfg.path = deck_path();
  cfg.source.assign(reinterpret_cast<const char*>(data), size);
  if (cfg.source.empty()) cfg.source = " ";  // empty source means "read the file"
  cfg.dry_run = true;
  cfg.sandbox.enabled = true;
  cfg.sandbox.instructions = 50000;
  cfg.sandbox.memory_mb = 32;
  cfg.sandbox.particles = 3000;
  std::ostringstream out;
  sphlua::lua::DeckRunner runner(cfg, out);
  try {
    runner.run();
  } catch (const sphlua::lua::DeckError&) {
    // the expected end of a bad deck
  }
  return 0;
}
