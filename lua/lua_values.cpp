#include "lua_values.hpp"

#include <cstdint>
#include <cstring>
#include <set>
#include <stdexcept>

#include "convert.hpp"
#include "errors.hpp"

namespace sphlua::lua {

namespace {

constexpr int kMaxDepth = 64;

template <class T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof v);
  out.append(b, sizeof b);
}

void save(lua_State* L, int index, std::string& out, const std::string& path, std::set<const void*>& open, int depth) {
  index = lua_absindex(L, index);
  switch (lua_type(L, index)) {
    case LUA_TNIL: out += 'z'; return;
    case LUA_TBOOLEAN: out += lua_toboolean(L, index) ? 'T' : 'F'; return;
    case LUA_TNUMBER:
      if (lua_isinteger(L, index)) {
        out += 'i';
        put<std::int64_t>(out, lua_tointeger(L, index));
      } else {
        out += 'd';
        put<double>(out, lua_tonumber(L, index));
      }
      return;
    case LUA_TSTRING: {
      std::size_t n = 0;
      const char* s = lua_tolstring(L, index, &n);
      out += 's';
      put<std::uint64_t>(out, n);
      out.append(s, n);
      return;
    }
    case LUA_TTABLE: {
      const void* id = lua_topointer(L, index);
      if (open.count(id)) throw OptionError(path + " contains itself (a cycle): only trees of tables can be saved");
      if (depth >= kMaxDepth) throw OptionError(path + " nests tables more than 64 deep");
      if (!lua_checkstack(L, 4)) throw OptionError("out of Lua stack while saving " + path);
      open.insert(id);
      out += 't';
      const std::size_t count_at = out.size();
      put<std::uint64_t>(out, 0);
      std::uint64_t count = 0;
      lua_pushnil(L);
      while (lua_next(L, index)) {
        std::string key;
        if (lua_type(L, -2) == LUA_TSTRING) key = path + "." + lua_tostring(L, -2);
        else if (lua_type(L, -2) == LUA_TNUMBER) {
          lua_pushvalue(L, -2);
          key = path + "[" + lua_tostring(L, -1) + "]";
          lua_pop(L, 1);
        } else if (lua_type(L, -2) == LUA_TBOOLEAN) key = path + (lua_toboolean(L, -2) ? "[true]" : "[false]");
        else throw OptionError(path + " has a key that is a " + type_name(L, -2) + ": keys must be numbers, strings or booleans");
        save(L, -2, out, key, open, depth + 1);
        save(L, -1, out, key, open, depth + 1);
        ++count;
        lua_pop(L, 1);
      }
      std::memcpy(out.data() + count_at, &count, sizeof count);
      open.erase(id);
      return;
    }
    default:
      throw OptionError(path + " is a " + type_name(L, index) +
                        ": only nil, booleans, numbers, strings and tables of them can be checkpointed");
  }
}

struct Parser {
  lua_State* L;
  const std::string& b;
  std::size_t at = 0;

  [[noreturn]] void bad(const char* what) const { throw std::runtime_error(std::string("saved deck values: ") + what); }
  template <class T>
  T get() {
    if (b.size() - at < sizeof(T)) bad("cut short");
    T v;
    std::memcpy(&v, b.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  void value(int depth) {
    if (depth > kMaxDepth) bad("nested too deeply");
    if (!lua_checkstack(L, 4)) bad("out of Lua stack");
    if (at >= b.size()) bad("cut short");
    const char tag = b[at++];
    switch (tag) {
      case 'z': lua_pushnil(L); return;
      case 'T': lua_pushboolean(L, 1); return;
      case 'F': lua_pushboolean(L, 0); return;
      case 'i': lua_pushinteger(L, static_cast<lua_Integer>(get<std::int64_t>())); return;
      case 'd': lua_pushnumber(L, get<double>()); return;
      case 's': {
        const auto n = get<std::uint64_t>();
        if (n > b.size() - at) bad("string runs past the end");
        lua_pushlstring(L, b.data() + at, static_cast<std::size_t>(n));
        at += static_cast<std::size_t>(n);
        return;
      }
      case 't': {
        const auto n = get<std::uint64_t>();
        if (n > (b.size() - at) / 2) bad("table larger than its bytes");
        lua_createtable(L, 0, 0);
        for (std::uint64_t k = 0; k < n; ++k) {
          value(depth + 1);
          if (lua_isnil(L, -1) || (lua_type(L, -1) == LUA_TNUMBER && lua_tonumber(L, -1) != lua_tonumber(L, -1)))
            bad("nil or NaN table key");
          value(depth + 1);
          lua_rawset(L, -3);
        }
        return;
      }
      default: bad("unknown tag");
    }
  }
};

}  // namespace

std::string save_lua_value(lua_State* L, int index, const std::string& what) {
  std::string out;
  std::set<const void*> open;
  save(L, index, out, what, open, 0);
  return out;
}

void push_lua_value(lua_State* L, const std::string& bytes) {
  const int top = lua_gettop(L);
  Parser p{L, bytes};
  try {
    p.value(0);
    if (p.at != bytes.size()) p.bad("trailing bytes");
  } catch (...) {
    lua_settop(L, top);
    throw;
  }
}

}  // namespace sphlua::lua
