// sphlua.so, what require "sphlua" loads from Lua's cpath: Lua's entry point
// in front of the deck API of libsphlua_lua (sphlua/lua_state.hpp).
#include <sphlua/lua_state.hpp>

extern "C" __attribute__((visibility("default"))) int luaopen_sphlua(lua_State* L) {
  return sphlua::open_deck_api(L);
}
