// sphlua DECK.lua [name=value ...] [--out DIR] [--dry-run] [--progress] [--steps N] [--threads N]
//        [--max-particles N] [--max-memory MB] [--sandbox ...] [--restart FILE]
//
// Exit codes (docs/running.md has the table, with what each leaves on disk):
// 0 success; 1 a runtime error in the deck's Lua code (callbacks included,
// and an option error after a run has written output) or an internal error;
// 2 a usage, syntax or option error, a refused bound or --restart
// checkpoint: nothing ran, nothing was written; 3 a numerical failure of the
// run (sphlua::RunError: a stability guard); 4 the sandbox stopped the deck
// (a refused call or an exceeded bound); 5 the output could not be written
// (unwritable directory, disk full; earlier output stays readable); 6
// interrupted by SIGINT or SIGTERM (the run finished its step and wrote a
// checkpoint if the deck checkpoints, the final snapshot and the summary).
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <sphlua/deck.hpp>
#include <sphlua/parallel/threads.hpp>

#include "field_list.hpp"
#include "interrupt.hpp"
#include "model_list.hpp"
#include "sandbox_options.hpp"
#include "suggest.hpp"

namespace {

namespace fs = std::filesystem;
using sphlua::DeckError;

struct Arguments {
  std::string deck;
  std::vector<std::string> assignments;
  std::string out;
  bool dry_run = false;
  bool list_params = false;  // print the deck's sph.params as JSON and stop
  bool progress = false;
  long steps = 0;    // > 0: stop after this many steps (benchmarks)
  int threads = 0;   // > 0: engine threads; 0: OMP_NUM_THREADS or all cores
  double max_particles = 0;  // > 0: --max-particles
  double max_memory_mb = 0;  // > 0: --max-memory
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
  deck.parameters_only(args.list_params);
  deck.steps(args.steps).restart(args.restart).max_particles(args.max_particles).max_memory(args.max_memory_mb)
      .bound_spelling("--max-particles N", "--max-memory MB");
  if (args.sandbox.enabled) deck.sandbox(args.sandbox.limits);

  if (!fs::exists(args.deck)) {
    std::cerr << "sphlua: cannot open deck '" << args.deck << "'\n";
    return 2;
  }
  if (args.list_params && !args.assignments.empty()) {
    std::cerr << "sphlua: --list-params prints the deck's defaults: give no name=value (got '" << args.assignments.front()
              << "')\n";
    return 2;
  }
  if (!args.dry_run && !args.list_params) {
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
  } catch (const sphlua::DeckInternalError& e) {  // std::bad_alloc, a bug
    if (e.partial()) result = *e.partial();
    std::cout << result.printed << std::flush;
    std::cerr << e.what() << '\n';
    status = 1;
  }
  // A summary whenever a run was attempted, however the deck ended: it
  // replaces the "running" one the run started with.
  if (args.list_params) {
    if (status == 0) std::cout << result.parameters_json() << '\n';
    return status;
  }
  if (!args.dry_run && (result.run_attempted || !result.metrics.empty())) {
    const fs::path file = out_dir / "summary.json";
    try {
      result.write_summary(file.string());
    } catch (const std::exception& e) {
      std::cerr << "sphlua: " << e.what() << '\n';
      if (status == 0) status = 5;
    }
    std::cout << result.summary_text();
    std::cout << "   summary     " << file.string() << '\n';
  }
  return status;
}

// CLI11's own numeric checks answer "abc" with the type's whole range (309
// digits for a double): these say what is wanted and quote what was given.
// An integer may be written as a number with an exponent ("1e9"): it is
// handed on as its digits.
CLI::Validator positive_integer(long long max) {
  return CLI::Validator(
      [max](std::string& s) -> std::string {
        long long v = 0;
        const char* end = s.data() + s.size();
        auto [p, ec] = std::from_chars(s.data(), end, v);
        if (ec == std::errc() && p != end) {  // "1e9", "2.0": exact integers in other spellings
          char* stop = nullptr;
          const double d = std::strtod(s.c_str(), &stop);
          if (stop == s.c_str() + s.size() && std::isfinite(d) && d == std::floor(d)) {
            if (!(d <= static_cast<double>(max)) || d >= 9.2e18) return "must be at most " + std::to_string(max) + ", got '" + s + "'";
            v = static_cast<long long>(d);
            p = end;
          }
        }
        if (ec == std::errc::result_out_of_range || (ec == std::errc() && p == end && v > max))
          return "must be at most " + std::to_string(max) + ", got '" + s + "'";
        if (ec != std::errc() || p != end || v < 1) return "must be a positive integer, got '" + s + "'";
        s = std::to_string(v);
        return {};
      },
      "N >= 1");
}

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double v = s.empty() ? 0.0 : std::strtod(s.c_str(), &end);
        if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v) || errno == ERANGE || !(v > 0))
          return "must be a positive number, got '" + s + "'";
        return {};
      },
      "X > 0");
}

// CLI11 answers a misspelt option with "The following argument was not
// expected: --thread"; this names the option meant. "" when every long
// option of argv is one of the app's (the extra argument is something else).
std::string unknown_long_options(const CLI::App& app, int argc, char** argv) {
  std::vector<std::string> known;
  for (const CLI::Option* o : app.get_options())
    for (const auto& name : o->get_lnames()) known.push_back("--" + name);
  std::string message;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    if (arg.rfind("--", 0) != 0) continue;
    const std::string name = arg.substr(0, arg.find('='));
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    message += "sphlua: unknown option " + name;
    if (auto meant = sphlua::lua::closest(name, known)) message += " (did you mean " + *meant + "?)";
    message += '\n';
  }
  return message.empty() ? message : message + "Run with --help for the options.\n";
}

}  // namespace

int main(int argc, char** argv) {
  sphlua::lua::interrupt::install();
  CLI::App app{"sphlua: SPH for impact mechanics; runs a Lua input deck"};
  Arguments args;
  app.add_option("deck", args.deck, "the deck, a Lua file")->required();
  app.add_option("parameters", args.assignments, "overrides of the deck's sph.params, as name=value");
  app.add_option("--out", args.out, "output directory (default: out/<deck name>)");
  app.add_flag("--dry-run", args.dry_run,
               "check the deck and describe the scene (bodies counted, not filled), print the pipeline and stop "
               "before running; writes nothing");
  app.add_flag("--list-params", args.list_params,
               "print the parameters the deck declares with sph.params (name, type, default) as JSON and stop: "
               "nothing else of the deck runs");
  app.add_flag("--progress", args.progress, "print a progress line during the run");
  app.add_option("--steps", args.steps, "stop after N steps, whatever the deck's t_end or max_steps (benchmarks)")
      ->transform(positive_integer(std::numeric_limits<long>::max()));
  app.add_option("--threads", args.threads, "threads of the engine (default: OMP_NUM_THREADS, else all cores)")
      ->transform(positive_integer(4096));
  app.add_option("--max-particles", args.max_particles,
                 "refuse a deck whose bodies are estimated at more than N particles (given, it replaces the "
                 "default memory bound)")
      ->check(positive_number());
  app.add_option("--max-memory", args.max_memory_mb,
                 "refuse a deck whose bodies are estimated to need more than MB megabytes "
                 "(default: half of this machine's memory)")
      ->check(positive_number());
  sphlua::add_sandbox_options(app, args.sandbox, positive_integer(std::numeric_limits<long long>::max()),
                              positive_number());
  app.add_option("--restart", args.restart, "continue from a checkpoint written by sim:checkpoint (same deck and parameters)");
  app.set_version_flag("--version", std::string("sphlua ") + sphlua::version());
  app.add_flag_callback(
      "--list-fields",
      [] {
        sphlua::lua::print_field_list(std::cout);
        throw CLI::Success();
      },
      "print every per-particle field and derived quantity (name, units, meaning, the effect that allocates it) and exit");
  app.add_flag_callback(
      "--list-models",
      [] {
        sphlua::lua::print_model_list(std::cout);
        throw CLI::Success();
      },
      "print the equations of state, strength models and optional passes with their parameters (range, default, units) and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (dynamic_cast<const CLI::ExtrasError*>(&e))
      if (const std::string message = unknown_long_options(app, argc, argv); !message.empty()) {
        std::cerr << message;
        return 2;
      }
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
