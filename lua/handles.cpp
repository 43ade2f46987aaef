#include "handles.hpp"

#include "boundary.hpp"
#include "suggest.hpp"

namespace sphlua::lua {

namespace {

// Upvalues: 1 methods table, 2 field reader (C function or nil), 3 display
// name, 4 array of field names.
int index_handle(lua_State* L) {
  if (lua_type(L, 2) == LUA_TSTRING) {
    lua_pushvalue(L, 2);
    if (lua_rawget(L, lua_upvalueindex(1)) != LUA_TNIL) return 1;
    lua_pop(L, 1);
    if (lua_iscfunction(L, lua_upvalueindex(2))) {
      const lua_CFunction reader = lua_tocfunction(L, lua_upvalueindex(2));
      lua_settop(L, 2);
      if (int n = reader(L)) return n;
    }
  }
  std::vector<std::string> methods, fields;
  lua_pushnil(L);
  while (lua_next(L, lua_upvalueindex(1))) {
    lua_pop(L, 1);
    if (lua_type(L, -1) == LUA_TSTRING) methods.emplace_back(lua_tostring(L, -1));
  }
  const auto n_fields = static_cast<lua_Integer>(lua_rawlen(L, lua_upvalueindex(4)));
  for (lua_Integer i = 1; i <= n_fields; ++i) {
    lua_rawgeti(L, lua_upvalueindex(4), i);
    fields.emplace_back(lua_tostring(L, -1));
    lua_pop(L, 1);
  }
  const std::string display = lua_tostring(L, lua_upvalueindex(3));
  const std::string key = lua_type(L, 2) == LUA_TSTRING ? lua_tostring(L, 2) : "";
  const std::string what = lua_type(L, 2) == LUA_TSTRING ? "'" + key + "'"
                                                         : std::string("of type ") + luaL_typename(L, 2);
  // A field is read (s.time), a method called (s:max("p")): the list says which is which.
  throw DeckError(ErrorKind::Option, where(L) + display + " has no field or method " + what + " " +
                                         suggestion_in_groups(key, {{"fields", fields}, {"methods", methods}}));
}

}  // namespace

void define_type(lua_State* L, const char* type, const char* display, const luaL_Reg* meta,
                 const luaL_Reg* methods, FieldReader fields, const std::vector<std::string>& field_names) {
  luaL_newmetatable(L, type);
  lua_pushstring(L, display);
  lua_setfield(L, -2, "__display");
  // getmetatable(handle) must not hand out __gc: calling it by hand would
  // destroy the C++ object a second time at collection.
  lua_pushstring(L, display);
  lua_setfield(L, -2, "__metatable");
  if (meta) luaL_setfuncs(L, meta, 0);

  lua_newtable(L);
  if (methods) luaL_setfuncs(L, methods, 0);
  if (fields)
    lua_pushcfunction(L, fields);
  else
    lua_pushnil(L);
  lua_pushstring(L, display);
  lua_createtable(L, static_cast<int>(field_names.size()), 0);
  for (std::size_t i = 0; i < field_names.size(); ++i) {
    lua_pushstring(L, field_names[i].c_str());
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  lua_pushcclosure(L, guarded<"index", index_handle>, 4);
  lua_setfield(L, -2, "__index");
  lua_pop(L, 1);
}

}  // namespace sphlua::lua
