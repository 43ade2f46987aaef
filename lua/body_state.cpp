// sim:body{ rho = ..., e = ..., p = ..., T = ... }: the initial state per
// particle, each a number or a function of position (as velocity is); the
// rules are the engine's (materials/initial_state.hpp).
#include <cmath>

#include <fmt/format.h>

#include "bindings.hpp"
#include "body_options.hpp"
#include "convert.hpp"
#include "errors.hpp"

namespace sphlua::lua {

namespace {

// Reads `key` as a number (stored in `value`) or a function (its stack index in `fn`).
bool read_one(OptionReader& opt, lua_State* L, const char* key, double& value, int& fn) {
  switch (opt.push(key)) {
    case LUA_TNIL: lua_pop(L, 1); return false;
    case LUA_TFUNCTION: fn = lua_gettop(L); return true;  // stays on the stack for the calls
    case LUA_TNUMBER:
      value = to_number(L, -1, opt.name(key));
      lua_pop(L, 1);
      return true;
    default: {
      const std::string got = type_name(L, -1);
      opt.fail(key, "must be a number or a function(x, y, z) returning one, got " + got);
    }
  }
}

double call_at(lua_State* L, int fn, const Vec3& x, const OptionReader& opt, const char* key) {
  lua_pushvalue(L, fn);
  for (double c : x) lua_pushnumber(L, c);
  const std::string error = protected_call(L, 3, 1);
  if (!error.empty()) throw DeckError(ErrorKind::Script, error);
  if (lua_type(L, -1) != LUA_TNUMBER) {
    const std::string got = type_name(L, -1);
    opt.fail(key, fmt::format("function returned {} at ({}, {}, {}); it must return a number", got, number_text(x[0]),
                              number_text(x[1]), number_text(x[2])));
  }
  const double v = lua_tonumber(L, -1);
  lua_pop(L, 1);
  return v;
}

}  // namespace

StateOptions read_state(OptionReader& opt, lua_State* L, const MaterialSpec& material) {
  StateOptions s;
  s.keys.rho = read_one(opt, L, "rho", s.constant.rho, s.fn_rho);
  s.keys.e = read_one(opt, L, "e", s.constant.e, s.fn_e);
  s.keys.p = read_one(opt, L, "p", s.constant.p, s.fn_p);
  s.keys.T = read_one(opt, L, "T", s.constant.T, s.fn_T);
  try {
    check_state_keys(material, s.keys);
  } catch (const InitialStateError& e) {
    throw OptionError(opt.name(e.key.c_str()) + ": " + e.what());
  }
  return s;
}

void evaluate_state(lua_State* L, const StateOptions& s, const MaterialSpec& material, BodySpec& body,
                    const OptionReader& opt) {
  if (!s.keys.any()) return;
  if (!lua_checkstack(L, 8)) throw OptionError("Lua stack exhausted");
  body.rho.resize(body.x.size());
  body.e.resize(body.x.size());
  const bool uniform = !s.fn_rho && !s.fn_e && !s.fn_p && !s.fn_T;
  for (std::size_t i = 0; i < body.x.size(); ++i) {
    StateValues v = s.constant;
    if (s.fn_rho) v.rho = call_at(L, s.fn_rho, body.x[i], opt, "rho");
    if (s.fn_e) v.e = call_at(L, s.fn_e, body.x[i], opt, "e");
    if (s.fn_p) v.p = call_at(L, s.fn_p, body.x[i], opt, "p");
    if (s.fn_T) v.T = call_at(L, s.fn_T, body.x[i], opt, "T");
    try {
      const InitialState st = resolve_state(material, s.keys, v);
      body.rho[i] = st.rho;
      body.e[i] = st.e;
    } catch (const InitialStateError& e) {
      const Vec3& x = body.x[i];
      const std::string at = uniform ? "" : fmt::format(" at ({}, {}, {})", number_text(x[0]), number_text(x[1]),
                                                        number_text(x[2]));
      throw OptionError(fmt::format("{}: body '{}'{}: {}", opt.name(e.key.c_str()), body.name, at, e.what()));
    }
  }
}

}  // namespace sphlua::lua
