#include "convert.hpp"

#include <cmath>

#include <fmt/format.h>

namespace sphlua::lua {

std::string type_name(lua_State* L, int index) {
  if (lua_type(L, index) == LUA_TUSERDATA && lua_getmetatable(L, index)) {
    lua_getfield(L, -1, "__display");  // our handle metatables carry a display name
    std::string name = lua_isstring(L, -1) ? lua_tostring(L, -1) : "userdata";
    lua_pop(L, 2);
    return name;
  }
  return luaL_typename(L, index);
}

std::string number_text(double v) { return fmt::format("{}", v); }

double to_number(lua_State* L, int index, const std::string& what) {
  if (lua_type(L, index) != LUA_TNUMBER)
    throw OptionError(what + " must be a number, got " + type_name(L, index));
  const double v = lua_tonumber(L, index);
  if (!std::isfinite(v)) throw OptionError(what + " must be a finite number, got " + number_text(v));
  return v;
}

Vec3 to_vector(lua_State* L, int index, int max_len, const std::string& what) {
  index = lua_absindex(L, index);
  const std::string expected = max_len == 1 ? "an array of 1 number"
                                            : fmt::format("an array of 1 to {} numbers", max_len);
  if (lua_type(L, index) != LUA_TTABLE)
    throw OptionError(what + " must be " + expected + ", got " + type_name(L, index));
  // Count every key, so that {1, 2, z = 3} or {[5] = 1} is refused, not half read.
  long keys = 0;
  lua_pushnil(L);
  while (lua_next(L, index)) {
    ++keys;
    lua_pop(L, 1);
  }
  const auto n = static_cast<long>(lua_rawlen(L, index));
  if (keys != n) throw OptionError(what + " must be " + expected + " (a plain array, no named keys)");
  if (n < 1 || n > max_len)
    throw OptionError(fmt::format("{} must be {}, got {} value{}", what, expected, n, n == 1 ? "" : "s"));
  Vec3 v{0, 0, 0};
  for (long i = 1; i <= n; ++i) {
    lua_rawgeti(L, index, i);
    v[static_cast<std::size_t>(i - 1)] = to_number(L, -1, fmt::format("element {} of {}", i, what));
    lua_pop(L, 1);
  }
  return v;
}

void push_vector(lua_State* L, const Vec3& v, int n) {
  lua_createtable(L, n, 0);
  for (int i = 0; i < n; ++i) {
    lua_pushnumber(L, v[static_cast<std::size_t>(i)]);
    lua_rawseti(L, -2, i + 1);
  }
}

void push_array(lua_State* L, const std::vector<double>& values) {
  lua_createtable(L, static_cast<int>(values.size()), 0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    lua_pushnumber(L, values[i]);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
}

}  // namespace sphlua::lua
