// Conversions between Lua values and engine types. All of them throw
// OptionError (never luaL_error), so they may be used in guarded functions.
#pragma once
#include <new>
#include <string>
#include <utility>
#include <vector>

#include <lua.hpp>

#include "api/scene.hpp"
#include "errors.hpp"

namespace sphlua::lua {

// Lua type name; for our userdata the type's own name ("shape", "material").
std::string type_name(lua_State* L, int index);

// Shortest text that reads back as the same double.
std::string number_text(double v);

// A finite number, or OptionError "<what> must be a number, got string".
double to_number(lua_State* L, int index, const std::string& what);

// A Lua array of 1..max_len numbers (missing components are 0), or OptionError
// naming `what` ("option 'gravity'") and the expected length.
Vec3 to_vector(lua_State* L, int index, int max_len, const std::string& what);

void push_vector(lua_State* L, const Vec3& v, int n = 3);
void push_array(lua_State* L, const std::vector<double>& values);

// Userdata handles. Metatables are created by define_type (handles.cpp).
template <class T, class... Args>
T& new_handle(lua_State* L, const char* type, Args&&... args) {
  void* memory = lua_newuserdatauv(L, sizeof(T), 0);
  T* handle = new (memory) T{std::forward<Args>(args)...};
  luaL_setmetatable(L, type);
  return *handle;
}

template <class T>
T* test_handle(lua_State* L, int index, const char* type) {
  return static_cast<T*>(luaL_testudata(L, index, type));
}

// The handle at `index`, or OptionError "<what> must be a <display>, got number".
template <class T>
T& check_handle(lua_State* L, int index, const char* type, const std::string& what,
                const char* display) {
  if (T* h = test_handle<T>(L, index, type)) return *h;
  throw OptionError(what + " must be " + display + ", got " + type_name(L, index));
}

}  // namespace sphlua::lua
