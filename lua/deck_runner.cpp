#include "deck_runner.hpp"

#include <lua.hpp>

#include "bindings.hpp"
#include "context.hpp"

namespace sphlua::lua {

int traceback_handler(lua_State* L) {
  if (lua_touserdata(L, 1) == &dry_run_sentinel) return 1;  // not an error
  const char* message = lua_tostring(L, 1);
  if (!message) {
    if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING)
      message = lua_tostring(L, -1);
    else
      message = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  }
  // Errors raised by the binding are complete (file:line of the deck call and
  // what is wrong); a traceback would only bury them.
  if (DeckContext::get(L).last_message == message) {
    lua_pushstring(L, message);
    return 1;
  }
  luaL_traceback(L, L, message, 1);
  return 1;
}

std::string protected_call(lua_State* L, int nargs, int nresults) {
  const int function = lua_gettop(L) - nargs;
  lua_pushcfunction(L, traceback_handler);
  lua_insert(L, function);
  if (lua_pcall(L, nargs, nresults, function) == LUA_OK) {
    lua_remove(L, function);
    return {};
  }
  std::string message = lua_tostring(L, -1) ? lua_tostring(L, -1) : "(error object is not a string)";
  lua_settop(L, function - 1);
  return message.empty() ? "(empty error message)" : message;
}

DeckRunner::DeckRunner(DeckConfig config, std::ostream& out)
    : ctx_(std::make_unique<DeckContext>(std::move(config), out)) {}

DeckRunner::~DeckRunner() {
  // Lua first: its finalisers release shapes, while the context (and the
  // engines the handles point into) must still exist.
  if (L_) lua_close(L_);
}

const DeckRecord& DeckRunner::record() const { return ctx_->record; }

void DeckRunner::fail(ErrorKind kind, const std::string& message) {
  ctx_->record.deck_error = message;
  throw DeckError(kind, message);
}

void DeckRunner::run() {
  if (L_) fail(ErrorKind::Usage, "a DeckRunner runs its deck once");
  L_ = luaL_newstate();
  if (!L_) fail(ErrorKind::Script, "cannot create a Lua state (out of memory)");
  open_deck_environment(L_);
  ctx_->install(L_);
  register_deck_api(L_);

  lua_pushcfunction(L_, traceback_handler);
  // Text only; the chunk name is "@" + the path as given, so messages quote it.
  const int loaded = luaL_loadfilex(L_, ctx_->config.path.c_str(), "t");
  if (loaded != LUA_OK) {
    const std::string message = lua_tostring(L_, -1);
    lua_settop(L_, 0);
    fail(loaded == LUA_ERRSYNTAX ? ErrorKind::Syntax : ErrorKind::Usage, message);
  }
  if (lua_pcall(L_, 0, 0, 1) != LUA_OK) {
    if (lua_touserdata(L_, -1) == &dry_run_sentinel) {
      lua_settop(L_, 0);
      return;
    }
    const char* text = lua_tostring(L_, -1);
    const std::string message = text ? text : "(error object is not a string)";
    const ErrorKind kind = message == ctx_->last_message ? ctx_->last_kind : ErrorKind::Script;
    lua_settop(L_, 0);
    fail(kind, message);
  }
  lua_settop(L_, 0);
  if (ctx_->dry_run_done) return;
  try {
    check_overrides_consumed(*ctx_);
  } catch (const DeckError& e) {
    fail(e.kind(), e.what());
  }
}

}  // namespace sphlua::lua
