// SIGINT and SIGTERM. The sphlua executable installs the handlers (the
// library and the in-process tests never do); the binding reads the flag.
// The first signal asks the deck to stop: a run in progress finishes its
// step, writes a checkpoint (if the deck checkpoints), its final snapshot
// and series (Simulation::set_interrupt), and sim:run() then raises the
// interrupt; Lua code outside a run stops at its next instruction (a count
// hook set from the handler, as the stand-alone lua interpreter does). The
// deck ends with ErrorKind::Interrupted (exit 6, summary status
// "interrupted"). A second signal ends the process at once, by the signal.
#pragma once
#include <atomic>
#include <string>

struct lua_State;

namespace sphlua::lua::interrupt {

// Installs the handlers (sigaction); sphlua's main only.
void install();

// 0, or the first signal received.
int received();
// The flag the engine polls between steps (nonzero once a signal came).
const std::atomic<int>* flag();
// "SIGINT", "SIGTERM", or "signal N".
std::string signal_name(int sig);

// The deck's main Lua state, hooked by a signal outside engine runs
// (nullptr: none). Decks side by side in one process (a host's threads)
// replace each other's watch: only the executable, which runs one deck,
// installs the handlers that use it.
void watch(lua_State* L);
// Ends the watch of L if it is still the watched state.
void unwatch(lua_State* L);

// While alive, the engine is running: a signal only sets the flag, so that
// the deck's callbacks finish and the step completes.
class EngineRun {
 public:
  EngineRun();
  ~EngineRun();
  EngineRun(const EngineRun&) = delete;
  EngineRun& operator=(const EngineRun&) = delete;
};

}  // namespace sphlua::lua::interrupt
