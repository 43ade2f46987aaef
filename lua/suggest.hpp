// "Did you mean" for misspelt names: the engine's (core/suggest.hpp), so
// that the Lua layer's messages and the engine's suggest alike.
#pragma once
#include "core/suggest.hpp"

namespace sphlua::lua {

using sphlua::closest;
using sphlua::edit_distance;
using sphlua::join;
using sphlua::suggestion;
using sphlua::suggestion_in_groups;

}  // namespace sphlua::lua
