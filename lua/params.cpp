// sph.params{ name = default, ... }: the deck's declared parameters, with the
// command line's name=value overrides converted to each default's type.
#include <cmath>
#include <map>

#include "bindings.hpp"
#include "boundary.hpp"
#include "context.hpp"
#include "convert.hpp"
#include "suggest.hpp"

namespace sphlua::lua {

namespace {

constexpr const char* params_type = "sphlua.params";

std::vector<std::string> names_of(const std::map<std::string, ParamValue>& values) {
  std::vector<std::string> names;
  for (const auto& entry : values) names.push_back(entry.first);
  return names;
}

ParamValue read_default(lua_State* L, int index, const std::string& name) {
  switch (lua_type(L, index)) {
    case LUA_TBOOLEAN: return static_cast<bool>(lua_toboolean(L, index));
    case LUA_TSTRING: return std::string(lua_tostring(L, index));
    case LUA_TNUMBER:
      if (lua_isinteger(L, index)) return static_cast<long long>(lua_tointeger(L, index));
      if (!std::isfinite(lua_tonumber(L, index)))
        throw OptionError("parameter '" + name + "' must have a finite default");
      return static_cast<double>(lua_tonumber(L, index));
    default:
      throw OptionError("parameter '" + name + "' has a default of type " + type_name(L, index) +
                        "; a parameter's default is a number, a boolean or a string");
  }
}

// Converts a command-line value to the type of the default.
ParamValue parse_override(lua_State* L, const std::string& name, const ParamValue& fallback,
                          const std::string& text) {
  const std::string given = "command-line parameter '" + name + "=" + text + "': ";
  if (std::holds_alternative<bool>(fallback)) {
    if (text == "true") return true;
    if (text == "false") return false;
    throw OptionError(given + "expected true or false (the default is a boolean)");
  }
  if (std::holds_alternative<std::string>(fallback)) return text;

  // Numbers are parsed the way Lua reads them (1e3 and 0x10 work as in a deck).
  // An integer stays an integer (n=300 can drive a loop); 12.5 overrides 10.
  if (text.empty() || lua_stringtonumber(L, text.c_str()) == 0)
    throw OptionError(given + "expected a number (the default is a number)");
  ParamValue v = lua_isinteger(L, -1) ? ParamValue(static_cast<long long>(lua_tointeger(L, -1)))
                                      : ParamValue(static_cast<double>(lua_tonumber(L, -1)));
  lua_pop(L, 1);
  if (std::holds_alternative<double>(fallback) && std::holds_alternative<long long>(v))
    return static_cast<double>(std::get<long long>(v));  // v0 = 10.0 stays a float
  return v;
}

void push_value(lua_State* L, const ParamValue& v) {
  if (auto b = std::get_if<bool>(&v)) lua_pushboolean(L, *b);
  else if (auto i = std::get_if<long long>(&v)) lua_pushinteger(L, static_cast<lua_Integer>(*i));
  else if (auto d = std::get_if<double>(&v)) lua_pushnumber(L, *d);
  else lua_pushstring(L, std::get<std::string>(v).c_str());
}

int params(lua_State* L) {
  DeckContext& ctx = DeckContext::get(L);
  if (ctx.params_declared)
    throw OptionError("may be called only once (parameters were declared at " + site_name(ctx.params_site) + ")");
  if (lua_gettop(L) != 1 || lua_type(L, 1) != LUA_TTABLE)
    throw OptionError("expects one table of parameters with their defaults: sph.params{ name = default, ... }");

  std::map<std::string, ParamValue> values;
  lua_pushnil(L);
  while (lua_next(L, 1)) {
    if (lua_type(L, -2) != LUA_TSTRING)
      throw OptionError("parameters are written name = default; got a value without a name");
    const std::string name = lua_tostring(L, -2);
    values.emplace(name, read_default(L, -1, name));
    lua_pop(L, 1);
  }

  const auto& overrides = ctx.config.overrides;
  for (std::size_t k = 0; k < overrides.size(); ++k) {
    const auto& [name, text] = overrides[k];
    for (std::size_t j = 0; j < k; ++j)
      if (overrides[j].first == name) throw OptionError("parameter '" + name + "' is given twice on the command line");
    auto it = values.find(name);
    if (it == values.end())
      throw OptionError("unknown parameter '" + name + "' on the command line " + suggestion(name, names_of(values)));
    it->second = parse_override(L, name, it->second, text);
  }

  ctx.params_declared = true;
  ctx.params_site = where(L);
  ctx.record.parameters = values;
  if (ctx.config.stop_at_params) throw DryRunStop{};  // --list-params: the declaration is all it needs

  lua_createtable(L, 0, static_cast<int>(values.size()));
  for (const auto& [name, value] : values) {
    push_value(L, value);
    lua_setfield(L, -2, name.c_str());
  }
  luaL_setmetatable(L, params_type);
  return 1;
}

// Reading an undeclared parameter (p.v00) is a typo, not nil.
int params_index(lua_State* L) {
  const DeckContext& ctx = DeckContext::get(L);
  const std::string key = lua_type(L, 2) == LUA_TSTRING ? lua_tostring(L, 2) : "";
  throw OptionError("unknown parameter '" + key + "' " + suggestion(key, names_of(ctx.record.parameters)));
}

}  // namespace

void check_overrides_consumed(const DeckContext& ctx) {
  if (ctx.params_declared || ctx.config.overrides.empty()) return;
  const auto& [name, text] = ctx.config.overrides.front();
  throw DeckError(ErrorKind::Usage, ctx.config.path + ": command-line parameter '" + name + "=" + text +
                                        "' given, but the deck declares no parameters (it never calls sph.params)");
}

void register_params(lua_State* L, int sph) {
  luaL_newmetatable(L, params_type);
  lua_pushcfunction(L, (guarded<"sph.params", params_index>));
  lua_setfield(L, -2, "__index");
  lua_pop(L, 1);

  lua_pushcfunction(L, (guarded<"sph.params", params>));
  lua_setfield(L, sph, "params");
}

}  // namespace sphlua::lua
