// Per-deck state of the binding, kept behind a registry key of the lua_State.
// Binding functions fetch it with DeckContext::get(L); nothing is global, so
// two decks can run in one process (the in-process tests do).
#pragma once
#include <exception>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <lua.hpp>

#include "deck.hpp"
#include "errors.hpp"
#include "simulation_state.hpp"

namespace sphlua::lua {

struct MaterialEntry {
  MaterialSpec spec;
  std::string site;  // "file:line: " of the sph.material call
};

// The error value raised by sim:run() in dry-run mode: the runner recognises it
// by address and ends the deck successfully.
inline char dry_run_sentinel = 0;

struct DeckContext {
  DeckContext(DeckConfig cfg, std::ostream& output);

  static DeckContext& get(lua_State* L);
  void install(lua_State* L);

  // Remembers the error the boundary is about to raise, so the runner can tell a
  // binding error (clean message, known kind) from one raised by Lua code.
  void note_error(ErrorKind kind, const char* message);

  SimState& sim(int id) { return *sims.at(static_cast<std::size_t>(id)); }

  // A value the deck may use but that looks wrong (a unit slip): "file:line:
  // warning: <text>" on stderr at once, and in record.warnings (summary.json).
  // The deck goes on.
  void warn(lua_State* L, const std::string& text);

  DeckConfig config;
  std::ostream& out;
  DeckRecord record;

  bool params_declared = false;
  std::string params_site;
  std::vector<MaterialEntry> materials;
  std::vector<std::unique_ptr<SimState>> sims;
  // The deck's bodies so far, estimated before their fills (resources.hpp).
  double estimated_particles = 0;
  double estimated_bytes = 0;
  const SimState* running = nullptr;  // the simulation inside sim:run() (no other may start in its callbacks)
  bool dry_run_done = false;
  bool restart_done = false;  // --restart is applied to the deck's first sim:run()

  // The thread running the current build or run call; Lua functions the engine
  // calls back (predicates, hooks) run on it.
  lua_State* active = nullptr;

  // A Lua error inside a callback the engine made (shape predicate) cannot be
  // thrown through engine code that may be parallel: it is parked here and
  // raised once the engine call returns. The mutex serialises the Lua calls.
  std::mutex callback_mutex;
  std::string callback_error;

  // What a host's on_step callback threw (Deck::on_step): Deck::run rethrows
  // it as it is once the deck has failed because of it.
  std::exception_ptr host_exception;

  ErrorKind last_kind = ErrorKind::Script;
  std::string last_message;
};

// Sets ctx.active for the duration of a call that may call back into Lua.
class ActiveThread {
 public:
  ActiveThread(DeckContext& ctx, lua_State* L) : ctx_(ctx), saved_(ctx.active) { ctx.active = L; }
  ~ActiveThread() { ctx_.active = saved_; }
  ActiveThread(const ActiveThread&) = delete;
  ActiveThread& operator=(const ActiveThread&) = delete;

 private:
  DeckContext& ctx_;
  lua_State* saved_;
};

}  // namespace sphlua::lua
