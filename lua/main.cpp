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
#include <sphlua/deck.hpp>
#include <sphlua/parallel/threads.hpp>

#include "field_list.hpp"
#include "sandbox_options.hpp"

namespace {

namespace fs = std::filesystem;
using sphlua::DeckError;

struct Arguments {
  std::string deck;
  std::vector<std::string> assignments;
  std::string out;
  bool dry_run = false;
  bool progress = false;
  long steps = 0;    // > 0: stop after this many steps (benchmarks)
  int threads = 0;   // > 0: engine threads; 0: OMP_NUM_THREADS or all cores
  sphlua::SandboxArguments sandbox;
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

// "v0=20" is an override; anything else is a usage error, found before the deck runs.
bool check_assignments(const std::vector<std::string>& in) {
  for (const std::string& a : in) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "sphlua: '" << a << "' is not a parameter override; write name=value\n";
      return false;
    }
  }
  return true;
}

int run(const Arguments& args) {
  if (args.threads > 0) sphlua::set_threads(args.threads);
  if (!check_assignments(args.assignments)) return 2;
  const fs::path out_dir = args.out.empty() ? fs::path("out") / fs::path(args.deck).stem() : fs::path(args.out);
  sphlua::Deck deck(args.deck);
  deck.arguments(args.assignments).output(out_dir.string()).dry_run(args.dry_run).progress(args.progress);
  deck.steps(args.steps).restart(args.restart);
  if (args.sandbox.enabled) deck.sandbox(args.sandbox.limits);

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

  int status = 0;
  sphlua::DeckResult result;
  try {
    result = deck.run();
    std::cout << result.printed << std::flush;
  } catch (const DeckError& e) {
    if (e.partial()) result = *e.partial();
    std::cout << result.printed << std::flush;
    std::cerr << e.what() << '\n';
    status = e.exit_code();
  }
  // A summary whenever a run was attempted, also if the deck failed later on.
  if (!args.dry_run && (result.run_attempted || !result.metrics.empty())) {
    const fs::path file = out_dir / "summary.json";
    try {
      result.write_summary(file.string());
    } catch (const std::exception& e) {
      std::cerr << "sphlua: " << e.what() << '\n';
      if (status == 0) status = 1;
    }
    std::cout << result.summary_text();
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
  sphlua::add_sandbox_options(app, args.sandbox);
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
  sphlua::apply_sandbox_options(app, args.sandbox);
  try {
    return run(args);
  } catch (const std::exception& e) {
    std::cerr << "sphlua: internal error: " << e.what() << '\n';
    return 1;
  }
}
