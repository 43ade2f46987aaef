#include "context.hpp"

#include <iostream>
#include <utility>

#include "boundary.hpp"

namespace sphlua::lua {

namespace {
// Its address is the registry key; the value is unused.
const char context_key = 0;
}  // namespace

DeckContext::DeckContext(DeckConfig cfg, std::ostream& output)
    : config(std::move(cfg)), out(output) {
  record.deck = config.path;
}

DeckContext& DeckContext::get(lua_State* L) {
  lua_rawgetp(L, LUA_REGISTRYINDEX, &context_key);
  auto* ctx = static_cast<DeckContext*>(lua_touserdata(L, -1));
  lua_pop(L, 1);
  return *ctx;  // installed before any binding can run
}

void DeckContext::install(lua_State* L) {
  lua_pushlightuserdata(L, this);
  lua_rawsetp(L, LUA_REGISTRYINDEX, &context_key);
}

void DeckContext::warn(lua_State* L, const std::string& text) {
  const std::string message = where(L) + "warning: " + text;
  record.warnings.push_back(message);
  std::cerr << message << std::endl;
}

void DeckContext::note_error(ErrorKind kind, const char* message) {
  last_kind = kind;
  last_message = message ? message : "";
}

}  // namespace sphlua::lua

int sphlua::DeckError::exit_code() const noexcept { return lua::exit_code(kind_); }

namespace sphlua::lua {

int exit_code(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::Usage:
    case ErrorKind::Syntax:
    case ErrorKind::Option: return 2;
    case ErrorKind::Run: return 3;
    case ErrorKind::Output: return 5;
    case ErrorKind::Script: return 1;
    case ErrorKind::Sandbox: return 4;
    case ErrorKind::Interrupted: return 6;
  }
  return 1;
}

const char* status_name(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::Usage:
    case ErrorKind::Syntax:
    case ErrorKind::Option: return "usage";
    case ErrorKind::Script: return "lua_error";
    case ErrorKind::Run: return "numerical";
    case ErrorKind::Sandbox: return "sandbox";
    case ErrorKind::Output: return "output";
    case ErrorKind::Interrupted: return "interrupted";
  }
  return "lua_error";
}

}  // namespace sphlua::lua
