// What a host adds to a deck run in process (sphlua/deck.hpp): the functions
// it registered, as sph.host.<name>, and its step callbacks, installed on
// every simulation after the deck's own. The sphlua executable registers
// neither: there sph.host is empty.
#include <exception>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "bindings.hpp"
#include "boundary.hpp"
#include "context.hpp"
#include "convert.hpp"
#include "suggest.hpp"

namespace sphlua::lua {

namespace {

constexpr const char* host_table_type = "sphlua.host";

std::vector<std::string> function_names(const DeckContext& ctx) {
  std::vector<std::string> names;
  for (const auto& entry : ctx.config.functions) names.push_back(entry.first);
  return names;
}

HostValue to_host_value(lua_State* L, int index) {
  const std::string what = "argument #" + std::to_string(index);
  switch (lua_type(L, index)) {
    case LUA_TNONE:
    case LUA_TNIL: return std::monostate{};
    case LUA_TBOOLEAN: return static_cast<bool>(lua_toboolean(L, index));
    case LUA_TNUMBER:
      if (lua_isinteger(L, index)) return static_cast<long long>(lua_tointeger(L, index));
      return static_cast<double>(lua_tonumber(L, index));
    case LUA_TSTRING: {
      std::size_t n = 0;
      const char* s = lua_tolstring(L, index, &n);
      return std::string(s, n);
    }
    case LUA_TTABLE: {
      std::vector<double> values;
      const auto n = static_cast<lua_Integer>(lua_rawlen(L, index));
      values.reserve(static_cast<std::size_t>(n));
      for (lua_Integer k = 1; k <= n; ++k) {
        const bool number = lua_rawgeti(L, index, k) == LUA_TNUMBER;
        const double v = number ? lua_tonumber(L, -1) : 0.0;
        lua_pop(L, 1);
        if (!number) throw OptionError(what + " must be an array of numbers (element " + std::to_string(k) + " is not)");
        values.push_back(v);
      }
      return values;
    }
    default:
      throw OptionError(what + " is a " + type_name(L, index) +
                        "; host functions take nil, booleans, numbers, strings and arrays of numbers");
  }
}

void push_host_value(lua_State* L, const HostValue& v) {
  std::visit(
      [L](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>) lua_pushnil(L);
        else if constexpr (std::is_same_v<T, bool>) lua_pushboolean(L, x);
        else if constexpr (std::is_same_v<T, long long>) lua_pushinteger(L, static_cast<lua_Integer>(x));
        else if constexpr (std::is_same_v<T, double>) lua_pushnumber(L, x);
        else if constexpr (std::is_same_v<T, std::string>) lua_pushlstring(L, x.data(), x.size());
        else push_array(L, x);
      },
      v);
}

// Upvalue 1: the function's index in DeckContext::config.functions. As
// guarded<> does, but the deck-facing name is known only at run time.
int host_call(lua_State* L) {
  ErrorKind kind = ErrorKind::Script;
  {
    const Sandbox::BindingScope no_memory_errors(L);
    std::string function = "sph.host";
    try {
      const DeckContext& ctx = DeckContext::get(L);
      const auto& [name, fn] = ctx.config.functions.at(static_cast<std::size_t>(lua_tointeger(L, lua_upvalueindex(1))));
      function += "." + name;
      std::vector<HostValue> args;
      for (int i = 1; i <= lua_gettop(L); ++i) args.push_back(to_host_value(L, i));
      const std::vector<HostValue> results = fn(args);
      if (!lua_checkstack(L, static_cast<int>(results.size()) + 1)) throw OptionError("returned too many values");
      for (const HostValue& r : results) push_host_value(L, r);
      return static_cast<int>(results.size());
    } catch (...) {
      kind = push_current_exception(L, function.c_str());
    }
  }
  return raise_error(L, kind);
}

// sph.host.typo says what the host registered instead of "attempt to call a
// nil value"; a deck that runs under several hosts tests with rawget(sph.host, name).
int host_index(lua_State* L) {
  const DeckContext& ctx = DeckContext::get(L);
  const std::string key = lua_type(L, 2) == LUA_TSTRING ? lua_tostring(L, 2) : "";
  if (ctx.config.functions.empty())
    throw OptionError("no host function '" + key + "': this host registers none (a host program adds them, "
                      "see docs/embedding.md; test with rawget(sph.host, name))");
  throw OptionError("no host function '" + key + "' " + suggestion(key, function_names(ctx)));
}

// The engine-side hook of a host callback. What the callback throws is kept
// for Deck::run to rethrow; the deck sees a Script error ending its run.
struct HostHook {
  DeckContext* ctx;
  SimState* sim;
  StepHook hook;

  void operator()(StepView& view) const {
    try {
      hook(view);
    } catch (...) {
      ctx->host_exception = std::current_exception();
      std::string what = "an exception that is not a std::exception";
      try {
        throw;
      } catch (const std::exception& e) {
        what = e.what();
      } catch (...) {
      }
      sim->hook_error = sim->site + "sim:run: the host's step callback failed: " + what;
      throw DeckError(ErrorKind::Script, sim->hook_error);
    }
  }
};

}  // namespace

void register_host_functions(lua_State* L, int sph) {
  const DeckContext& ctx = DeckContext::get(L);
  lua_createtable(L, 0, static_cast<int>(ctx.config.functions.size()));
  for (std::size_t k = 0; k < ctx.config.functions.size(); ++k) {
    lua_pushinteger(L, static_cast<lua_Integer>(k));
    lua_pushcclosure(L, host_call, 1);
    lua_setfield(L, -2, ctx.config.functions[k].first.c_str());
  }
  luaL_newmetatable(L, host_table_type);
  lua_pushcfunction(L, (guarded<"sph.host", host_index>));
  lua_setfield(L, -2, "__index");
  lua_setmetatable(L, -2);
  lua_setfield(L, sph, "host");
}

void install_host_hooks(DeckContext& ctx, SimState& sim) {
  for (const auto& [every, hook] : ctx.config.hooks) sim.engine->add_hook(every, HostHook{&ctx, &sim, hook});
}

}  // namespace sphlua::lua
