#include "deck_runner.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <lua.hpp>

#include "bindings.hpp"
#include "context.hpp"
#include "interrupt.hpp"
#include "sandbox.hpp"

namespace sphlua::lua {

namespace {

// "file:line: " of the innermost Lua function on the stack, for an error
// whose value carries no position (error(nil), error({}), error("", 0)).
// In a fixed buffer: the Lua calls after it may raise (longjmp) and must not
// skip a C++ destructor.
struct Site {
  char text[LUA_IDSIZE + 32] = "";
};
Site innermost_lua_site(lua_State* L) {
  Site site;
  lua_Debug ar;
  for (int level = 1; lua_getstack(L, level, &ar); ++level)
    if (lua_getinfo(L, "Sl", &ar) && ar.currentline > 0) {
      std::snprintf(site.text, sizeof site.text, "%s:%d: ", ar.short_src, ar.currentline);
      break;
    }
  return site;
}

}  // namespace

int traceback_handler(lua_State* L) {
  if (lua_touserdata(L, 1) == &dry_run_sentinel) return 1;  // not an error
  const char* message = lua_tostring(L, 1);
  if (message && !*message) {
    const Site site = innermost_lua_site(L);
    message = lua_pushfstring(L, "%s(empty error message)", site.text);
  }
  if (!message) {
    if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) {
      message = lua_tostring(L, -1);
    } else {
      const Site site = innermost_lua_site(L);
      message = lua_pushfstring(L, "%s(error object is a %s value)", site.text, luaL_typename(L, 1));
    }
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
  int status = LUA_OK;
  {
    // Every callback gets its own instruction budget, and only its Lua code
    // may fail to allocate (not this C++ frame around it).
    const Sandbox::CallbackScope budget(L);
    status = lua_pcall(L, nargs, nresults, function);
  }
  if (status == LUA_OK) {
    lua_remove(L, function);
    return {};
  }
  std::string message = lua_tostring(L, -1) ? lua_tostring(L, -1) : "(error object is not a string)";
  lua_settop(L, function - 1);
  return message.empty() ? "(empty error message)" : message;
}

DeckRunner::DeckRunner(DeckConfig config, std::ostream& out)
    : ctx_(std::make_unique<DeckContext>(std::move(config), out)) {}

namespace {

// The deck's text, for the "-- sphlua: sandbox" marker (read_sandbox_marker).
std::string text_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

DeckRunner::~DeckRunner() {
  // Lua first: its finalisers release shapes, while the context (and the
  // engines the handles point into) must still exist.
  if (L_) {
    interrupt::unwatch(L_);
    lua_close(L_);
  }
}

const DeckRecord& DeckRunner::record() const { return ctx_->record; }

std::vector<SimulationResult> DeckRunner::take_simulations() {
  std::vector<SimulationResult> out;
  for (const auto& sim : ctx_->sims)
    if (sim->engine) out.emplace_back(sim->name, sim->stats, std::shared_ptr<Simulation>(std::move(sim->engine)));
  return out;
}

std::exception_ptr DeckRunner::host_exception() const { return ctx_->host_exception; }

void DeckRunner::fail(ErrorKind kind, const std::string& text) {
  std::string message = text;
  if (sandbox_ && sandbox_->explain(message)) kind = ErrorKind::Sandbox;
  // A signal stops the deck wherever it is (a Lua error raised by the
  // interrupt hook, or any error on the way out).
  if (interrupt::received()) kind = ErrorKind::Interrupted;
  // "Nothing ran" (exit 2) is false once a run has written output: the
  // same errors after it are errors of the deck's code.
  const bool refusal = kind == ErrorKind::Usage || kind == ErrorKind::Syntax || kind == ErrorKind::Option;
  if (refusal && ctx_->record.run_attempted) kind = ErrorKind::Script;
  ctx_->record.deck_error = message;
  ctx_->record.failure = kind;
  ctx_->record.running = false;
  throw DeckError(kind, message);
}

void DeckRunner::run() {
  if (L_) fail(ErrorKind::Usage, "a DeckRunner runs its deck once");
  const DeckConfig& cfg = ctx_->config;
  SandboxConfig sandbox = cfg.sandbox;
  // The deck's own request is read before any of its code runs, so no code of
  // it ever sees the unrestricted libraries; it can only switch the sandbox on.
  // A line meant as the request that is not one stops the deck: running it
  // unsandboxed would silently go against what its author asked for.
  const SandboxMarker marker = read_sandbox_marker(cfg.source.empty() ? text_of(cfg.path) : cfg.source);
  if (!marker.problem.empty())
    fail(ErrorKind::Usage, cfg.path + ":" + std::to_string(marker.line) + ": " + marker.problem + ": '" + marker.text +
                               "'. Write '-- sphlua: sandbox' before the deck's first line of code to run it in the "
                               "sandbox (or --sandbox), or remove the line to run it without");
  if (!sandbox.enabled) sandbox.enabled = marker.enabled;
  ctx_->record.sandboxed = sandbox.enabled;
  if (sandbox.enabled) {
    sandbox_ = std::make_unique<Sandbox>(sandbox, cfg.path, cfg.out_dir);
    L_ = sandbox_->new_state();
  } else {
    L_ = luaL_newstate();
    if (L_) open_deck_environment(L_);
  }
  if (!L_) fail(ErrorKind::Script, "cannot create a Lua state (out of memory)");
  ctx_->install(L_);
  interrupt::watch(L_);
  register_deck_api(L_);

  lua_pushcfunction(L_, traceback_handler);
  // Text only; the chunk name is "@" + the path as given, so messages quote it.
  const std::string chunk = "@" + cfg.path;
  const int loaded = cfg.source.empty()
                         ? luaL_loadfilex(L_, cfg.path.c_str(), "t")
                         : luaL_loadbufferx(L_, cfg.source.data(), cfg.source.size(), chunk.c_str(), "t");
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
  if (interrupt::received())  // a signal the deck's own code swallowed (pcall)
    fail(ErrorKind::Interrupted, cfg.path + ": interrupted by " + interrupt::signal_name(interrupt::received()));
  if (ctx_->dry_run_done) return;
  try {
    check_overrides_consumed(*ctx_);
  } catch (const DeckError& e) {
    fail(e.kind(), e.what());
  }
}

}  // namespace sphlua::lua
