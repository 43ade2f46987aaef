// The Lua/C++ boundary. Lua reports errors with longjmp, which would skip C++
// destructors, and C++ exceptions must never unwind through Lua's C frames. So
// binding code is written as ordinary C++ that throws, and guarded<> turns the
// exception into a Lua error only after every C++ object of the call is gone.
// Inside a guarded function never call luaL_error/luaL_check*: throw instead.
#pragma once
#include <algorithm>
#include <cstddef>
#include <string>

#include <lua.hpp>

#include "errors.hpp"
#include "sandbox.hpp"

namespace sphlua::lua {

// A string literal usable as a template argument: the deck-facing function name.
template <std::size_t N>
struct FunctionName {
  char text[N]{};
  constexpr FunctionName(const char (&s)[N]) { std::copy_n(s, N, text); }
};

// "file:line: " of the Lua code at `level` (1: whoever called the running C
// function), or "" when that is not Lua code.
std::string where(lua_State* L, int level = 1);

// "file:line" from a where() string, for quoting inside a message.
std::string site_name(const std::string& site);

// Called from a catch(...) only: pushes the complete message for the exception
// in flight ("file:line: function: what") and returns its kind.
ErrorKind push_current_exception(lua_State* L, const char* function);

// Records the message on top of the stack in the DeckContext and raises it.
int raise_error(lua_State* L, ErrorKind kind);

template <FunctionName Name, int (*F)(lua_State*)>
int guarded(lua_State* L) {
  ErrorKind kind = ErrorKind::Script;
  {
    const Sandbox::BindingScope no_memory_errors(L);  // none may longjmp over F's objects
    try {
      return F(L);
    } catch (...) {
      kind = push_current_exception(L, Name.text);
    }
  }
  return raise_error(L, kind);  // no C++ object of F is alive any more
}

}  // namespace sphlua::lua
