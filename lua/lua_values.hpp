// Plain Lua values (nil, booleans, numbers with their integer/float subtype,
// strings, and tables of these, nested) to bytes and back: the deck's own
// state in a checkpoint. Floats are stored as their 8 bytes, so a restored
// value is bitwise the saved one.
#pragma once
#include <string>

#include <lua.hpp>

namespace sphlua::lua {

// Serialises the value at `index`. Throws OptionError naming the path of the
// first value that is not plain ("save().probe[3] is a function").
std::string save_lua_value(lua_State* L, int index, const std::string& what);

// Pushes the value serialised in `bytes`. Throws std::runtime_error if the
// bytes are not a serialised value.
void push_lua_value(lua_State* L, const std::string& bytes);

}  // namespace sphlua::lua
