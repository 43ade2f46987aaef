// The command-line flags of the sandbox (main.cpp only: the library does not
// link CLI11). Any bound implies --sandbox: a bound that silently did nothing
// would be worse than none.
#pragma once
#include <CLI/CLI.hpp>
#include <sphlua/deck.hpp>

namespace sphlua {

struct SandboxArguments {
  bool enabled = false;
  SandboxLimits limits;
};

// `integer` and `number` check the values (main.cpp: positive, quoting a bad one).
inline void add_sandbox_options(CLI::App& app, SandboxArguments& c, const CLI::Validator& integer,
                                const CLI::Validator& number) {
  app.add_flag("--sandbox", c.enabled,
               "run an untrusted deck: no programs, no native modules, files only in the deck's folder "
               "(read) and the output directory, bounded Lua instructions and memory");
  app.add_option("--sandbox-instructions", c.limits.instructions,
                 "Lua instructions per callback and for the deck's top level (default 1e9; implies --sandbox)")
      ->transform(integer);
  app.add_option("--sandbox-memory", c.limits.memory_mb, "MB of Lua memory for the deck (default 1024; implies --sandbox)")
      ->check(number);
  app.add_option("--sandbox-particles", c.limits.particles, "particles per body (default 1e7; implies --sandbox)")
      ->check(number);
}

inline void apply_sandbox_options(const CLI::App& app, SandboxArguments& c) {
  if (app.count("--sandbox-instructions") || app.count("--sandbox-memory") || app.count("--sandbox-particles"))
    c.enabled = true;
}

}  // namespace sphlua
