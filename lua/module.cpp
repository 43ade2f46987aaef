// The deck API in a Lua state the host owns (sphlua/lua_state.hpp): what
// require "sphlua" gives Debian's lua5.4 or any other Lua host. The state
// owns the deck's context (a userdata in its registry, freed when the state
// closes), so the binding works as it does in the sphlua executable; only the
// sandbox and the command line are missing, and sph.configure and
// sph.run_deck stand in for the command line.
#include <filesystem>
#include <iostream>
#include <system_error>
#include <string>
#include <utility>
#include <vector>

#include <sphlua/deck.hpp>
#include <sphlua/lua_state.hpp>

#include "bindings.hpp"
#include "boundary.hpp"
#include "context.hpp"
#include "convert.hpp"
#include "options.hpp"

namespace sphlua {

namespace {

using lua::DeckContext;
using lua::OptionError;
using lua::OptionReader;

// Registry keys (their addresses): the userdata owning the context, and the sph table.
const char owner_key = 0;
const char table_key = 0;

struct ContextOwner {
  DeckContext* ctx;
};

int owner_gc(lua_State* L) {
  auto* owner = static_cast<ContextOwner*>(lua_touserdata(L, 1));
  delete owner->ctx;
  owner->ctx = nullptr;
  return 0;
}

// A parameter's value as name=value text, the way the command line gives it.
std::string value_text(lua_State* L, int index, const std::string& name) {
  switch (lua_type(L, index)) {
    case LUA_TBOOLEAN: return lua_toboolean(L, index) ? "true" : "false";
    case LUA_TSTRING: return lua_tostring(L, index);
    case LUA_TNUMBER:
      if (lua_isinteger(L, index)) return std::to_string(lua_tointeger(L, index));
      return lua::number_text(lua_tonumber(L, index));
    default:
      throw OptionError("parameter '" + name + "' is a " + lua::type_name(L, index) +
                        "; give a number, a boolean or a string");
  }
}

// { name = value, ... } at `index`, in name order (a Lua table has no other).
std::vector<std::pair<std::string, std::string>> read_params(lua_State* L, int index) {
  index = lua_absindex(L, index);
  if (lua_type(L, index) != LUA_TTABLE)
    throw OptionError("the parameters must be a table { name = value, ... }, got " + lua::type_name(L, index));
  std::vector<std::pair<std::string, std::string>> out;
  lua_pushnil(L);
  while (lua_next(L, index)) {
    if (lua_type(L, -2) != LUA_TSTRING) {
      lua_pop(L, 2);
      throw OptionError("parameters are given as name = value; got a value without a name");
    }
    const std::string name = lua_tostring(L, -2);
    out.emplace_back(name, value_text(L, -1, name));
    lua_pop(L, 1);
  }
  return out;
}

// args = arg: the entries 1..n of an array of "name=value" strings (the stock
// interpreter's script arguments); arg[0] and the interpreter's own are not read.
std::vector<std::pair<std::string, std::string>> read_args(lua_State* L, int index) {
  index = lua_absindex(L, index);
  if (lua_type(L, index) != LUA_TTABLE)
    throw OptionError("option 'args' must be an array of \"name=value\" strings, got " + lua::type_name(L, index));
  std::vector<std::pair<std::string, std::string>> out;
  const auto n = static_cast<lua_Integer>(lua_rawlen(L, index));
  for (lua_Integer k = 1; k <= n; ++k) {
    const bool text = lua_rawgeti(L, index, k) == LUA_TSTRING;
    const std::string a = text ? lua_tostring(L, -1) : "";
    lua_pop(L, 1);
    const auto eq = a.find('=');
    if (!text || eq == std::string::npos || eq == 0)
      throw OptionError("option 'args': element " + std::to_string(k) + " is not a parameter override; write name=value");
    out.emplace_back(a.substr(0, eq), a.substr(eq + 1));
  }
  return out;
}

void push_sph_table(lua_State* L) { lua_rawgetp(L, LUA_REGISTRYINDEX, &table_key); }

// sph.configure{ params = {...}, args = arg, out = DIR, steps = N, progress = BOOL, deck = NAME }
int sph_configure(lua_State* L) {
  DeckContext& ctx = DeckContext::get(L);
  if (ctx.params_declared || !ctx.sims.empty())
    throw OptionError("must come before sph.params and sph.simulation (it sets what they read)");
  if (lua_gettop(L) != 1) throw OptionError("expects one table of options: sph.configure{ params = { ... }, out = ... }");
  OptionReader opt(L, 1);
  std::vector<std::pair<std::string, std::string>> overrides;
  if (opt.push("params") != LUA_TNIL) overrides = read_params(L, -1);
  lua_pop(L, 1);
  if (opt.push("args") != LUA_TNIL)
    for (auto& a : read_args(L, -1)) overrides.push_back(std::move(a));
  lua_pop(L, 1);
  const auto out = opt.string("out");
  const auto steps = opt.integer("steps", lua::Range::at_least(1));
  const auto progress = opt.boolean("progress");
  const auto deck = opt.string("deck");
  opt.finish();

  if (out && !out->empty()) {
    std::error_code ec;
    std::filesystem::create_directories(*out, ec);
    if (ec) opt.fail("out", "'" + *out + "': cannot create the directory: " + ec.message());
  }
  ctx.config.overrides = std::move(overrides);
  if (out) ctx.config.out_dir = *out;
  if (steps) ctx.config.steps = static_cast<long>(*steps);
  if (progress) ctx.config.progress = *progress;
  if (deck) ctx.record.deck = ctx.config.path = *deck;
  push_sph_table(L);
  lua_pushstring(L, ctx.config.out_dir.c_str());
  lua_setfield(L, -2, "out_dir");
  return 0;
}

void push_series(lua_State* L, const std::map<std::string, Series>& all) {
  lua_createtable(L, 0, static_cast<int>(all.size()));
  for (const auto& [name, s] : all) {
    lua_createtable(L, 0, 2);
    lua::push_array(L, s.t);
    lua_setfield(L, -2, "t");
    lua::push_array(L, s.value);
    lua_setfield(L, -2, "v");
    lua_setfield(L, -2, name.c_str());
  }
}

void push_fields(lua_State* L, const SimulationResult& sim, const std::vector<std::string>& names) {
  lua_createtable(L, 0, static_cast<int>(names.size()));
  for (const std::string& name : names) {
    lua::push_array(L, sim.field(name));
    lua_setfield(L, -2, name.c_str());
  }
}

void push_result(lua_State* L, const DeckResult& r, bool all_fields, const std::vector<std::string>& fields) {
  lua_createtable(L, 0, 8);
  lua_pushstring(L, r.deck.c_str());
  lua_setfield(L, -2, "deck");
  lua_createtable(L, 0, static_cast<int>(r.parameters.size()));
  for (const auto& [name, value] : r.parameters) {
    std::visit(
        [L](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, bool>) lua_pushboolean(L, v);
          else if constexpr (std::is_same_v<T, long long>) lua_pushinteger(L, static_cast<lua_Integer>(v));
          else if constexpr (std::is_same_v<T, double>) lua_pushnumber(L, v);
          else lua_pushlstring(L, v.data(), v.size());
        },
        value);
    lua_setfield(L, -2, name.c_str());
  }
  lua_setfield(L, -2, "parameters");
  lua_createtable(L, 0, static_cast<int>(r.metrics.size()));
  for (const auto& [name, value] : r.metrics) {
    lua_pushnumber(L, value);
    lua_setfield(L, -2, name.c_str());
  }
  lua_setfield(L, -2, "metrics");
  if (r.stats) {
    lua::push_stats(L, *r.stats);
    lua_setfield(L, -2, "stats");
  }
  lua_pushstring(L, r.printed.c_str());
  lua_setfield(L, -2, "printed");
  lua_createtable(L, static_cast<int>(r.simulations.size()), 0);
  for (std::size_t k = 0; k < r.simulations.size(); ++k) {
    const SimulationResult& sim = r.simulations[k];
    lua_createtable(L, 0, 3);
    lua_pushstring(L, sim.name().c_str());
    lua_setfield(L, -2, "name");
    push_series(L, sim.series());
    lua_setfield(L, -2, "series");
    if (all_fields || !fields.empty()) {
      push_fields(L, sim, all_fields ? sim.fields() : fields);
      lua_setfield(L, -2, "fields");
    }
    lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
  }
  lua_setfield(L, -2, "simulations");
  if (!r.simulations.empty()) {  // the last simulation's, the common case of one
    lua_getfield(L, -1, "simulations");
    lua_rawgeti(L, -1, static_cast<lua_Integer>(r.simulations.size()));
    for (const char* key : {"series", "fields"}) {
      lua_getfield(L, -1, key);
      lua_setfield(L, -4, key);
    }
    lua_pop(L, 2);
  }
}

// sph.run_deck(path [, params [, options]]) -> result
int sph_run_deck(lua_State* L) {
  if (lua_type(L, 1) != LUA_TSTRING) throw OptionError("argument #1 must be the deck's path, got " + lua::type_name(L, 1));
  Deck deck(lua_tostring(L, 1));
  if (!lua_isnoneornil(L, 2))
    for (const auto& [name, text] : read_params(L, 2)) deck.set(name, text);
  bool all_fields = false;
  std::vector<std::string> fields;
  if (!lua_isnoneornil(L, 3)) {
    OptionReader opt(L, 3);
    if (const auto out = opt.string("out")) deck.output(*out);
    if (const auto steps = opt.integer("steps", lua::Range::at_least(1))) deck.steps(static_cast<long>(*steps));
    if (const auto threads = opt.integer("threads", lua::Range::at_least(1))) deck.threads(static_cast<int>(*threads));
    if (opt.boolean("sandbox").value_or(false)) deck.sandbox();
    if (opt.type("fields") == LUA_TBOOLEAN) all_fields = *opt.boolean("fields");
    else if (const auto names = opt.strings("fields")) fields = *names;
    opt.finish();
  }
  const DeckResult r = deck.run();  // a DeckError keeps its message and kind (boundary.cpp)
  push_result(L, r, all_fields, fields);
  return 1;
}

}  // namespace

int open_deck_api(lua_State* L) {
  push_sph_table(L);
  if (lua_type(L, -1) == LUA_TTABLE) return 1;  // this state has it already
  lua_pop(L, 1);

  auto* owner = static_cast<ContextOwner*>(lua_newuserdatauv(L, sizeof(ContextOwner), 0));
  owner->ctx = nullptr;
  lua_createtable(L, 0, 1);
  lua_pushcfunction(L, owner_gc);
  lua_setfield(L, -2, "__gc");
  lua_setmetatable(L, -2);
  owner->ctx = new DeckContext(lua::DeckConfig{}, std::cout);
  lua_rawsetp(L, LUA_REGISTRYINDEX, &owner_key);
  owner->ctx->install(L);

  lua::push_deck_api(L);
  lua_pushcfunction(L, (lua::guarded<"sph.configure", sph_configure>));
  lua_setfield(L, -2, "configure");
  lua_pushcfunction(L, (lua::guarded<"sph.run_deck", sph_run_deck>));
  lua_setfield(L, -2, "run_deck");
  lua_pushvalue(L, -1);
  lua_rawsetp(L, LUA_REGISTRYINDEX, &table_key);
  return 1;
}

}  // namespace sphlua
