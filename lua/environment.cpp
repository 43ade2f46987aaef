// The Lua environment a deck runs in. Kept to this one function so that the
// planned sandbox (allow list, guarded globals, limited require) replaces it
// without touching the rest of the binding.
#include "bindings.hpp"

namespace sphlua::lua {

void open_deck_environment(lua_State* L) {
  static const luaL_Reg libraries[] = {
      {LUA_GNAME, luaopen_base},          {LUA_TABLIBNAME, luaopen_table},
      {LUA_STRLIBNAME, luaopen_string},   {LUA_MATHLIBNAME, luaopen_math},
      {LUA_OSLIBNAME, luaopen_os},        {LUA_IOLIBNAME, luaopen_io},
      {LUA_COLIBNAME, luaopen_coroutine}, {LUA_UTF8LIBNAME, luaopen_utf8},
  };
  for (const luaL_Reg& lib : libraries) {
    luaL_requiref(L, lib.name, lib.func, 1);
    lua_pop(L, 1);
  }
}

}  // namespace sphlua::lua
