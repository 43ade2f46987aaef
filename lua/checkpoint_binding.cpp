// sim:checkpoint{ every = dt | every_wall = s, keep = N, save = f, restore = g }
// and, when sim:run() starts, the engine's checkpoint policy and --restart.
// The deck's identity in a checkpoint is a hash of its source text and its
// parameter values after overrides: a restart of another deck, or of the same
// deck with other parameters, is refused before anything runs.
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "bindings.hpp"
#include "boundary.hpp"
#include "context.hpp"
#include "convert.hpp"
#include "io/checkpoint.hpp"
#include "lua_values.hpp"
#include "options.hpp"

namespace sphlua::lua {

namespace {

int function_ref(lua_State* L, OptionReader& opt, const char* key) {
  const int type = opt.push(key);
  if (type == LUA_TNIL) {
    lua_pop(L, 1);
    return LUA_NOREF;
  }
  if (type != LUA_TFUNCTION) {
    const std::string got = type_name(L, -1);
    lua_pop(L, 1);
    opt.fail(key, "must be a function, got " + got);
  }
  return luaL_ref(L, LUA_REGISTRYINDEX);
}

std::string param_text(const ParamValue& v) {
  if (auto b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (auto i = std::get_if<long long>(&v)) return std::to_string(*i);
  if (auto d = std::get_if<double>(&v)) return fmt::format("{}", *d);  // shortest exact form
  return std::get<std::string>(v);
}

CheckpointIdentity identity(const DeckContext& ctx) {
  std::ifstream in(ctx.config.path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string source = text.str();
  CheckpointIdentity id;
  id.deck_hash = hex64(fnv1a64(source.data(), source.size()));
  for (const auto& [name, value] : ctx.record.parameters) id.params += name + "=" + param_text(value) + "\n";
  return id;
}

// The deck's save(): called by the engine while it writes a checkpoint, on
// the thread inside sim:run().
struct SaveDeckState {
  DeckContext* ctx;
  SimState* sim;
  int ref;

  std::string operator()() const {
    lua_State* L = ctx->active;
    const std::string site = sim->checkpoint.site + "sim:checkpoint: ";
    if (!L || !lua_checkstack(L, 4)) throw DeckError(ErrorKind::Script, site + "no Lua stack to call save() on");
    lua_rawgeti(L, LUA_REGISTRYINDEX, ref);
    std::string error = protected_call(L, 0, 1);
    if (!error.empty()) {
      sim->hook_error = error;
      throw DeckError(ErrorKind::Script, error);
    }
    try {
      std::string bytes = save_lua_value(L, -1, "save()");
      lua_pop(L, 1);
      return bytes;
    } catch (const OptionError& e) {
      lua_pop(L, 1);
      sim->hook_error = site + e.what();
      throw DeckError(ErrorKind::Script, sim->hook_error);
    }
  }
};

}  // namespace

int sim_checkpoint(lua_State* L) {
  SimState& sim = building_simulation(L, "sim:checkpoint", "checkpoints must be set up",
                                      "expects one table: sim:checkpoint{ every = dt, keep = 2, save = f, restore = g }");
  if (sim.checkpoint.enabled)
    throw OptionError("was already called for this simulation (at " + site_name(sim.checkpoint.site) + ")");
  OptionReader opt(L, 2);
  CheckpointEntry c;
  c.every = opt.number("every", 0.0, Range::positive());
  c.every_wall = opt.number("every_wall", 0.0, Range::positive());
  c.keep = static_cast<int>(opt.integer("keep", Range{1, 1e6}).value_or(c.keep));
  c.save_ref = function_ref(L, opt, "save");
  c.restore_ref = function_ref(L, opt, "restore");
  opt.finish();  // a misspelt key first: it explains a "missing" option
  if (c.every == 0 && c.every_wall == 0)
    throw OptionError("needs 'every' (simulated time between checkpoints) or 'every_wall' (seconds of wall time)");
  if ((c.save_ref == LUA_NOREF) != (c.restore_ref == LUA_NOREF))
    throw OptionError(c.save_ref == LUA_NOREF ? "option 'restore' needs 'save' (the function whose result it gets back)"
                                              : "option 'save' needs 'restore' (the function that gets its result back on --restart)");
  c.enabled = true;
  c.site = where(L);
  sim.checkpoint = c;
  return 0;
}

void setup_checkpoints(DeckContext& ctx, SimState& sim, lua_State* L) {
  const CheckpointEntry& c = sim.checkpoint;
  const bool restart = !ctx.config.restart.empty() && !ctx.restart_done;
  if (!c.enabled && !restart) return;
  const CheckpointIdentity id = identity(ctx);
  if (c.enabled) {
    CheckpointPolicy policy;
    policy.every = c.every;
    policy.every_wall = c.every_wall;
    policy.keep = c.keep;
    policy.id = id;
    if (c.save_ref != LUA_NOREF) policy.user_state = SaveDeckState{&ctx, &sim, c.save_ref};
    try {
      sim.engine->set_checkpoints(std::move(policy));
    } catch (const SceneError& e) {
      throw DeckError(ErrorKind::Option, c.site + "sim:checkpoint: " + e.what());
    }
  }
  if (!restart) return;
  ctx.restart_done = true;
  const std::string prefix = "sphlua: --restart " + ctx.config.restart + ": ";
  std::string user;
  try {
    user = sim.engine->restore(ctx.config.restart, id);
  } catch (const CheckpointError& e) {
    std::string message = std::string("sphlua: --restart: ") + e.what();
    if (e.kind == CheckpointError::Kind::Output)
      message += " (give --out the directory of the run that wrote the checkpoint; its checkpoints/ folder is in it)";
    throw DeckError(ErrorKind::Usage, message);
  } catch (const OutputError& e) {
    throw DeckError(ErrorKind::Output, prefix + e.what());
  }
  if (c.restore_ref == LUA_NOREF || user.empty()) return;
  lua_rawgeti(L, LUA_REGISTRYINDEX, c.restore_ref);
  try {
    push_lua_value(L, user);
  } catch (const std::runtime_error& e) {
    lua_pop(L, 1);
    throw DeckError(ErrorKind::Usage, prefix + "checkpoint is not usable: " + e.what());
  }
  const std::string error = protected_call(L, 1, 0);
  if (!error.empty()) throw DeckError(ErrorKind::Script, error);
}

}  // namespace sphlua::lua
