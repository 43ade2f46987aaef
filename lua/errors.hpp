// Errors of the Lua layer. Every failure a user can cause ends up as a
// DeckError whose message is complete and starts with the deck's file:line,
// so main only has to print it and pick the exit code.
#pragma once
#include <stdexcept>
#include <string>

#include <sphlua/deck.hpp>

namespace sphlua::lua {

// The kinds of failure and the error itself are public (sphlua/deck.hpp):
// a host catches the same DeckError the executable prints.
using ErrorKind = sphlua::DeckErrorKind;
using sphlua::DeckError;

// Exit codes of the sphlua executable, one per kind (documented in main.cpp
// and docs/running.md).
int exit_code(ErrorKind kind);

// The summary's "status" of a deck that failed this way: "usage",
// "lua_error", "numerical", "sandbox", "output", "interrupted".
const char* status_name(ErrorKind kind);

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
