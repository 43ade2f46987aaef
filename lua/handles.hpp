// The userdata handles a deck holds, and their metatables. Handles refer to
// deck state by id (owned by the DeckContext), except shapes, which own their
// ShapePtr because the engine's shapes are immutable and shared.
#pragma once
#include <string>
#include <vector>

#include <lua.hpp>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"

namespace sphlua::lua {

inline constexpr const char* material_type = "sphlua.material";
inline constexpr const char* shape_type = "sphlua.shape";
inline constexpr const char* simulation_type = "sphlua.simulation";
inline constexpr const char* body_type = "sphlua.body";
inline constexpr const char* view_type = "sphlua.view";

struct MaterialHandle {
  int id;  // index into DeckContext::materials
};

struct ShapeHandle {
  ShapePtr shape;
  int dim;           // 1, 2 or 3; the dimension of simulation it can fill
  std::string kind;  // "disc", "union", ... for messages
};

struct SimulationHandle {
  int id;  // index into DeckContext::sims
};

struct BodyHandle {
  int sim;
  int index;  // index into the scene's bodies (0-based)
};

struct ViewHandle {
  StepView* view;  // null outside the callback it was made for
  int sim;
};

// Field reader of a handle type: with the handle at 1 and the key at 2, pushes
// the field's value and returns 1, or returns 0 for an unknown key. May throw.
using FieldReader = int (*)(lua_State* L);

// Creates the metatable `type`. Indexing a handle looks up `methods`, then
// `fields`; any other key is an error listing what exists (typos in method
// names fail loudly instead of "attempt to call a nil value"). `meta` holds
// metamethods (__gc, __tostring, __add, ...).
void define_type(lua_State* L, const char* type, const char* display, const luaL_Reg* meta,
                 const luaL_Reg* methods, FieldReader fields, const std::vector<std::string>& field_names);

}  // namespace sphlua::lua
