// The Lua environment of a deck run outside the sandbox: a trusted deck is an
// ordinary Lua program and gets every standard library (package and debug
// included). Sandboxed decks get a reduced set instead (sandbox.cpp).
#include "bindings.hpp"

namespace sphlua::lua {

void open_deck_environment(lua_State* L) { luaL_openlibs(L); }

}  // namespace sphlua::lua
