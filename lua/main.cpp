// sphlua DECK.lua [name=value ...] [--out DIR] [--dry-run] [--progress] [--steps N] [--threads N]
//        [--sandbox ...] [--restart FILE]
//
// Exit codes: 0 success; 1 a runtime error in the deck's Lua code (callbacks
// included) or an internal error; 2 a usage, syntax or option error, or a
// refused --restart checkpoint (nothing ran); 3 a numerical failure of the
// run (sphlua::RunError); 4 the sandbox stopped the deck (a refused call or
// an exceeded bound); 5 the output could not be written (unwritable
// directory, disk full; earlier output stays readable).
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "api/simulation.hpp"
#include "parallel/threads.hpp"
#include "deck_runner.hpp"
#include "field_list.hpp"
#include "sandbox_options.hpp"
#include "summary.hpp"

namespace {

namespace fs = std::filesystem;
using sphlua::lua::DeckConfig;
using sphlua::lua::DeckError;

struct Arguments {
  std::string deck;
  std::vector<std::string> assignments;
  std::string out;
  bool dry_run = false;
  bool progress = false;
  long steps = 0;    // > 0: stop after this many steps (benchmarks)
  int threads = 0;   // > 0: engine threads; 0: OMP_NUM_THREADS or all cores
  sphlua::lua::SandboxConfig sandbox;
  std::string restart;
};

// An output directory we cannot write to is found before the deck runs, so
// a long run does not fail at its first snapshot.
std::string unwritable(const fs::path& dir) {
  const fs::path probe = dir / (".sphlua_probe." + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return std::strerror(errno);
  ::close(fd);
  ::unlink(probe.c_str());
  return {};
}

// "v0=20" -> {"v0", "20"}; anything else is a usage error.
bool split_assignments(const std::vector<std::string>& in, DeckConfig& cfg) {
  for (const std::string& a : in) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "sphlua: '" << a << "' is not a parameter override; write name=value\n";
      return false;
    }
    cfg.overrides.emplace_back(a.substr(0, eq), a.substr(eq + 1));
  }
  return true;
}

int run(const Arguments& args) {
  DeckConfig cfg;
  cfg.path = args.deck;
  cfg.dry_run = args.dry_run;
  cfg.progress = args.progress;
  cfg.steps = args.steps;
  if (args.threads > 0) sphlua::set_threads(args.threads);
  cfg.sandbox = args.sandbox;
  cfg.restart = args.restart;
  if (!split_assignments(args.assignments, cfg)) return 2;
  const fs::path out_dir = args.out.empty() ? fs::path("out") / fs::path(args.deck).stem() : fs::path(args.out);
  cfg.out_dir = out_dir.string();

  if (!fs::exists(args.deck)) {
    std::cerr << "sphlua: cannot open deck '" << args.deck << "'\n";
    return 2;
  }
  if (!args.dry_run) {
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec) {
      std::cerr << "sphlua: cannot create output directory '" << out_dir.string() << "': " << ec.message() << '\n';
      return 5;
    }
    if (const std::string why = unwritable(out_dir); !why.empty()) {
      std::cerr << "sphlua: output directory '" << out_dir.string() << "' is not writable: " << why << '\n';
      return 5;
    }
  }
  if (!args.restart.empty() && !fs::is_regular_file(args.restart)) {
    std::cerr << "sphlua: --restart: '" << args.restart << "' is not a checkpoint file\n";
    return 2;
  }

  sphlua::lua::DeckRunner runner(cfg, std::cout);
  int status = 0;
  try {
    runner.run();
  } catch (const DeckError& e) {
    std::cout.flush();
    std::cerr << e.what() << '\n';
    status = e.exit_code();
  }
  // A summary whenever a run was attempted, also if the deck failed later on.
  const auto& record = runner.record();
  if (!args.dry_run && (record.run_attempted || !record.metrics.empty())) {
    const fs::path file = out_dir / "summary.json";
    try {
      sphlua::lua::write_summary(file, record);
    } catch (const std::exception& e) {
      std::cerr << "sphlua: " << e.what() << '\n';
      if (status == 0) status = 1;
    }
    sphlua::lua::print_summary(std::cout, record);
    std::cout << "   summary     " << file.string() << '\n';
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sphlua: SPH for impact mechanics; runs a Lua input deck"};
  Arguments args;
  app.add_option("deck", args.deck, "the deck, a Lua file")->required();
  app.add_option("parameters", args.assignments, "overrides of the deck's sph.params, as name=value");
  app.add_option("--out", args.out, "output directory (default: out/<deck name>)");
  app.add_flag("--dry-run", args.dry_run, "build the scene, print the pipeline and stop before running");
  app.add_flag("--progress", args.progress, "print a progress line during the run");
  app.add_option("--steps", args.steps, "stop after N steps, whatever the deck's t_end or max_steps (benchmarks)")
      ->check(CLI::PositiveNumber);
  app.add_option("--threads", args.threads, "threads of the engine (default: OMP_NUM_THREADS, else all cores)")
      ->check(CLI::PositiveNumber);
  sphlua::lua::add_sandbox_options(app, args.sandbox);
  app.add_option("--restart", args.restart, "continue from a checkpoint written by sim:checkpoint (same deck and parameters)");
  app.set_version_flag("--version", std::string("sphlua ") + sphlua::version());
  app.add_flag_callback(
      "--list-fields",
      [] {
        sphlua::lua::print_field_list(std::cout);
        throw CLI::Success();
      },
      "print every per-particle field and derived quantity (name, units, meaning, the effect that allocates it) and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, version or the error
    return code == 0 ? 0 : 2;
  }
  sphlua::lua::apply_sandbox_options(app, args.sandbox);
  try {
    return run(args);
  } catch (const std::exception& e) {
    std::cerr << "sphlua: internal error: " << e.what() << '\n';
    return 1;
  }
}
