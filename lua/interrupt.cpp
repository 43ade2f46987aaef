#include "interrupt.hpp"

#include <signal.h>

#include <lua.hpp>

namespace sphlua::lua::interrupt {

namespace {

std::atomic<int> g_signal{0};
std::atomic<lua_State*> g_watched{nullptr};
std::atomic<int> g_engine_runs{0};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<lua_State*>::is_always_lock_free,
              "the signal handler needs lock-free atomics");

// Raised at the deck's next Lua instruction; the runner reports it as the
// interrupt (received() is set), with the deck line it stopped at.
const char* name_of(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal"; }

void stop_hook(lua_State* L, lua_Debug* ar) {
  lua_sethook(L, nullptr, 0, 0);
  // The deck line the hook stopped (luaL_error would name the caller's).
  if (lua_getinfo(L, "Sl", ar) && ar->currentline > 0)
    lua_pushfstring(L, "%s:%d: interrupted by %s", ar->short_src, ar->currentline, name_of(g_signal.load()));
  else
    lua_pushfstring(L, "interrupted by %s", name_of(g_signal.load()));
  lua_error(L);  // no C++ object is alive here: lua_error longjmps
}

void on_signal(int sig) {
  int none = 0;
  if (!g_signal.compare_exchange_strong(none, sig)) {
    // The second signal: the default action, at once (the output on disk is
    // whole: every file is renamed into place complete).
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(sig, &dfl, nullptr);
    raise(sig);
    return;
  }
  // Only a count hook: a call or return hook would also fire on the C
  // message handler the error goes through (an error in error handling).
  if (g_engine_runs.load() == 0)
    if (lua_State* L = g_watched.load()) lua_sethook(L, stop_hook, LUA_MASKCOUNT, 1);
}

}  // namespace

void install() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // writes in progress complete
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int received() { return g_signal.load(); }

const std::atomic<int>* flag() { return &g_signal; }

std::string signal_name(int sig) {
  if (sig == SIGINT) return "SIGINT";
  if (sig == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(sig);
}

void watch(lua_State* L) { g_watched.store(L); }

void unwatch(lua_State* L) {
  // Only its own: a deck that ends leaves another's watch in place.
  lua_State* mine = L;
  g_watched.compare_exchange_strong(mine, nullptr);
}

EngineRun::EngineRun() { g_engine_runs.fetch_add(1); }
EngineRun::~EngineRun() { g_engine_runs.fetch_sub(1); }

}  // namespace sphlua::lua::interrupt
