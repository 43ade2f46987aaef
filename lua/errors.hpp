// Errors of the Lua layer. Every failure a user can cause ends up as a
// DeckError whose message is complete and starts with the deck's file:line,
// so main only has to print it and pick the exit code.
#pragma once
#include <stdexcept>
#include <string>

namespace sphlua::lua {

enum class ErrorKind {
  Usage,   // command line or deck file unusable (missing file, stray override)
  Syntax,  // the deck does not compile
  Option,  // a bad option, argument or value: caught before anything runs
  Script,  // a runtime error in the deck's own Lua code (including callbacks)
  Run,     // the engine failed numerically (sphlua::RunError)
  Sandbox, // the sandbox refused a call or a bound was exceeded (sandbox.hpp)
  Output,  // the run's output could not be written (sphlua::OutputError)
  Interrupted,  // SIGINT or SIGTERM stopped the deck (interrupt.hpp)
};

// Exit codes of the sphlua executable, one per kind (documented in main.cpp
// and docs/running.md).
int exit_code(ErrorKind kind);

// The summary's "status" of a deck that failed this way: "usage",
// "lua_error", "numerical", "sandbox", "output", "interrupted".
const char* status_name(ErrorKind kind);

class DeckError : public std::runtime_error {
 public:
  DeckError(ErrorKind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }
  int exit_code() const { return lua::exit_code(kind_); }

 private:
  ErrorKind kind_;
};

// Thrown inside a binding function for a bad option or argument. The message
// lacks the location and the function name: the Lua boundary (boundary.hpp)
// prefixes "file:line: sph.function: " because only it knows both.
struct OptionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Thrown by sim:run() in dry-run mode: the boundary raises dry_run_sentinel
// (context.hpp) instead of a message, and the runner ends the deck successfully.
struct DryRunStop {};

}  // namespace sphlua::lua
