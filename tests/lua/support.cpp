#include "support.hpp"

#include <catch2/catch.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

namespace test {

namespace fs = std::filesystem;

namespace {

// One directory per test process, removed at exit unless SPHLUA_KEEP_TEST_FILES
// is set (to look at the decks and outputs of a failing test).
struct SessionDir {
  SessionDir() : path(fs::temp_directory_path() / ("sphlua-lua-tests-" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~SessionDir() {
    std::error_code ec;
    if (!std::getenv("SPHLUA_KEEP_TEST_FILES")) fs::remove_all(path, ec);
  }
  fs::path path;
};

fs::path session_dir() {
  static const SessionDir dir;
  return dir.path;
}

}  // namespace

const char* const bar_1d = R"(
local al = sph.material{ name = "al", rho0 = 2700, eos = { kind = "linear", K = 70e9 } }
local sim = sph.simulation{ dim = 1, max_steps = 4 }
local bar = sim:body{ name = "bar", material = al, shape = sph.segment{ from = 0, to = 0.01 }, dx = 0.001 }
)";

fs::path scratch_dir(const std::string& name) {
  static std::atomic<int> counter{0};
  fs::path d = session_dir() / (name + "-" + std::to_string(counter++));
  fs::create_directories(d);
  return d;
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path write_file(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

ExeResult run_sphlua(const std::string& args) {
  const fs::path dir = scratch_dir("exe");
  const std::string command = "cd '" SPHLUA_SOURCE_DIR "' && '" SPHLUA_EXE "' " + args + " >'" +
                              (dir / "stdout").string() + "' 2>'" + (dir / "stderr").string() + "'";
  const int raw = std::system(command.c_str());
  ExeResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(dir / "stdout");
  r.err = read_file(dir / "stderr");
  return r;
}

DeckOutcome run_deck(const std::string& path, const DeckOptions& options) {
  sphlua::lua::DeckConfig cfg;
  cfg.path = path;
  cfg.overrides = options.overrides;
  cfg.dry_run = options.dry_run;
  cfg.out_dir = options.out_dir;
  cfg.sandbox = options.sandbox;
  cfg.max_particles = options.max_particles;
  cfg.max_memory_mb = options.max_memory_mb;
  // Relative deck paths are relative to the source tree, as in the messages.
  const fs::path cwd = fs::current_path();
  fs::current_path(SPHLUA_SOURCE_DIR);
  std::ostringstream out;
  DeckOutcome outcome;
  {
    sphlua::lua::DeckRunner runner(cfg, out);
    try {
      runner.run();
      outcome.ok = true;
    } catch (const sphlua::lua::DeckError& e) {
      outcome.kind = e.kind();
      outcome.message = e.what();
    }
    outcome.record = runner.record();
  }
  fs::current_path(cwd);
  outcome.out = out.str();
  return outcome;
}

DeckOutcome run_text(const std::string& name, const std::string& text, const DeckOptions& options) {
  return run_deck(write_file(scratch_dir("deck") / name, text).string(), options);
}

std::string failure(const DeckOutcome& o, sphlua::lua::ErrorKind kind) {
  INFO(o.message);
  CHECK_FALSE(o.ok);
  CHECK(static_cast<int>(o.kind) == static_cast<int>(kind));
  return o.message;
}

}  // namespace test
