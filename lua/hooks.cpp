// sim:on_step{ every = N, function(s) ... end }: Lua callbacks at the end of
// steps. Only registered callbacks become engine hooks, so a deck without any
// never enters Lua during the run.
#include "bindings.hpp"
#include "boundary.hpp"
#include "context.hpp"
#include "convert.hpp"
#include "handles.hpp"
#include "options.hpp"

namespace sphlua::lua {

namespace {

// The engine-side hook: calls the deck's function with the shared view `s`
// pointed at the engine's state for the duration of the call.
struct LuaHook {
  DeckContext* ctx;
  SimState* sim;
  int ref;

  void operator()(StepView& view) const {
    lua_State* L = ctx->active;  // the thread inside sim:run()
    if (!L || !lua_checkstack(L, 6)) throw DeckError(ErrorKind::Script, sim->site + "sim:on_step: no Lua stack to call the callback on");
    if (sim->view_ref == LUA_NOREF) {
      push_view(L, sim->id, nullptr);
      sim->view_ref = luaL_ref(L, LUA_REGISTRYINDEX);
    }
    lua_rawgeti(L, LUA_REGISTRYINDEX, ref);
    lua_rawgeti(L, LUA_REGISTRYINDEX, sim->view_ref);
    // The registry keeps the userdata alive and Lua never moves it.
    auto* handle = static_cast<ViewHandle*>(lua_touserdata(L, -1));
    handle->view = &view;
    std::string error = protected_call(L, 1, 0);
    handle->view = nullptr;  // a view kept by the deck must not outlive the step
    if (!error.empty()) {
      sim->hook_error = error;  // in case the engine rewraps what we throw
      throw DeckError(ErrorKind::Script, error);
    }
  }
};

}  // namespace

int sim_on_step(lua_State* L) {
  SimState& sim = building_simulation(L, "sim:on_step", "callbacks must be registered",
                                      "expects one table: sim:on_step{ every = N, function(s) ... end }");
  OptionReader opt(L, 2);
  const long every = static_cast<long>(opt.integer("every", Range::at_least(1)).value_or(1));
  const long n = opt.positional_count();
  if (n > 1) throw OptionError("expects one function, got " + std::to_string(n) + " positional values");
  const int named = opt.push("fn");
  if (n == 1 && named != LUA_TNIL) throw OptionError("give the function either positionally or as 'fn', not both");
  if (n == 1) {
    lua_pop(L, 1);
    opt.push_positional(1);
  }
  if (lua_type(L, -1) != LUA_TFUNCTION) {
    const std::string got = type_name(L, -1);
    throw OptionError("expects a function(s) ... end (positionally or as 'fn'), got " + got);
  }
  opt.finish();
  const int ref = luaL_ref(L, LUA_REGISTRYINDEX);  // pops the function
  sim.hooks.push_back({every, ref, where(L)});
  return 0;
}

void install_hooks(DeckContext& ctx, SimState& sim) {
  for (const HookEntry& hook : sim.hooks) sim.engine->add_hook(hook.every, LuaHook{&ctx, &sim, hook.ref});
}

}  // namespace sphlua::lua
