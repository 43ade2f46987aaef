// The view `s` handed to callbacks (and returned by sim:state()): s.time,
// s.step, s.dt, and methods mapping onto sphlua::StepView. Bodies are named by
// string or by the handle sim:body returned.
#include <algorithm>

#include "bindings.hpp"
#include "boundary.hpp"
#include "context.hpp"
#include "convert.hpp"
#include "handles.hpp"
#include "options.hpp"
#include "suggest.hpp"

namespace sphlua::lua {

namespace {

ViewHandle& self(lua_State* L) {
  return check_handle<ViewHandle>(L, 1, view_type, "self", "a step view (use s:method(), not s.method())");
}

StepView& view_of(lua_State* L) {
  ViewHandle& h = self(L);
  if (!h.view)
    throw OptionError("this step view belongs to a callback that has returned; keep the numbers, not the view "
                      "(after the run, use sim:state())");
  return *h.view;
}

SimState& sim_of(lua_State* L) { return DeckContext::get(L).sim(self(L).sim); }

std::vector<std::string> body_names(const SimState& sim) {
  std::vector<std::string> names;
  for (const auto& b : sim.scene.bodies) names.push_back(b.name);
  return names;
}

// A body given by name or handle; -1 (all bodies) for nil when `optional`.
int body_arg(lua_State* L, int index, const SimState& sim, const std::string& what, bool optional) {
  switch (lua_type(L, index)) {
    case LUA_TNONE:
    case LUA_TNIL:
      if (optional) return -1;
      throw OptionError(what + " is required: a body name or the handle from sim:body");
    case LUA_TSTRING: {
      const std::string name = lua_tostring(L, index);
      const auto& bodies = sim.scene.bodies;
      for (std::size_t i = 0; i < bodies.size(); ++i)
        if (bodies[i].name == name) return static_cast<int>(i);
      throw OptionError("unknown body '" + name + "' " + suggestion(name, body_names(sim)));
    }
    default:
      if (auto* h = test_handle<BodyHandle>(L, index, body_type)) {
        if (h->sim != sim.id) throw OptionError(what + " is a body of another simulation");
        return h->index;
      }
      throw OptionError(what + " must be a body name or the handle from sim:body, got " + type_name(L, index));
  }
}

int optional_body(lua_State* L) { return body_arg(L, 2, sim_of(L), "argument #1 (body)", true); }

// nil | body | { body = ..., first = 1-based, count = n }
Selection selection_arg(lua_State* L, int index) {
  const SimState& sim = sim_of(L);
  if (lua_type(L, index) != LUA_TTABLE) return Selection{body_arg(L, index, sim, "the selection", true), 0, -1};
  OptionReader opt(L, index, "selection");
  Selection sel;
  opt.push("body");
  sel.body = body_arg(L, -1, sim, opt.name("body"), true);
  lua_pop(L, 1);
  sel.first = static_cast<long>(opt.integer("first", Range::at_least(1)).value_or(1)) - 1;
  sel.count = static_cast<long>(opt.integer("count", Range::non_negative()).value_or(-1));
  opt.finish();
  return sel;
}

std::string field_arg(lua_State* L) {
  if (lua_type(L, 2) != LUA_TSTRING)
    throw OptionError("argument #1 must be a field name (\"rho\", \"p\", ...), got " + type_name(L, 2));
  return lua_tostring(L, 2);
}

// The engine's refusal of a field name says what the scene has instead
// (the names s:max and s:values take, with a did-you-mean).
[[noreturn]] void unknown_field(const std::exception& e) { throw OptionError(e.what()); }

template <Reduce Op>
int reduce(lua_State* L) {
  StepView& v = view_of(L);
  const std::string field = field_arg(L);
  const Selection sel = selection_arg(L, 3);
  try {
    lua_pushnumber(L, v.reduce(field, Op, sel));
  } catch (const SceneError& e) {
    unknown_field(e);
  } catch (const std::invalid_argument& e) {
    unknown_field(e);
  }
  return 1;
}

int values(lua_State* L) {
  StepView& v = view_of(L);
  const std::string field = field_arg(L);
  const Selection sel = selection_arg(L, 3);
  try {
    push_array(L, v.values(field, sel));
  } catch (const SceneError& e) {
    unknown_field(e);
  } catch (const std::invalid_argument& e) {
    unknown_field(e);
  }
  return 1;
}

int kinetic_energy(lua_State* L) {
  lua_pushnumber(L, view_of(L).kinetic_energy(optional_body(L)));
  return 1;
}

int internal_energy(lua_State* L) {
  lua_pushnumber(L, view_of(L).internal_energy(optional_body(L)));
  return 1;
}

int total_energy(lua_State* L) {
  lua_pushnumber(L, view_of(L).total_energy(optional_body(L)));
  return 1;
}

int momentum(lua_State* L) {
  push_vector(L, view_of(L).momentum(optional_body(L)));
  return 1;
}

int contact_force(lua_State* L) {
  StepView& v = view_of(L);
  push_vector(L, v.contact_force(body_arg(L, 2, sim_of(L), "argument #1 (body)", false)));
  return 1;
}

// A plane given by name.
int plane_arg(lua_State* L, int index, const SimState& sim) {
  if (lua_type(L, index) != LUA_TSTRING)
    throw OptionError("argument #1 (plane) must be the name given to sim:plane, got " + type_name(L, index));
  const std::string name = lua_tostring(L, index);
  std::vector<std::string> names;
  for (std::size_t k = 0; k < sim.scene.planes.size(); ++k) {
    if (sim.scene.planes[k].name == name) return static_cast<int>(k);
    names.push_back(sim.scene.planes[k].name);
  }
  if (names.empty()) throw OptionError("unknown plane '" + name + "': the simulation has no sim:plane");
  throw OptionError("unknown plane '" + name + "' " + suggestion(name, names));
}

// s:wall_force(plane [, body]): the force the plane exerts (on one body, or all)
int wall_force(lua_State* L) {
  StepView& v = view_of(L);
  const SimState& sim = sim_of(L);
  push_vector(L, v.wall_force(plane_arg(L, 2, sim), body_arg(L, 3, sim, "argument #2 (body)", true)));
  return 1;
}

// s:wall_heat(plane [, body]): the heat rate of AV on the pairs with the plane's ghosts [W]
int wall_heat(lua_State* L) {
  StepView& v = view_of(L);
  const SimState& sim = sim_of(L);
  lua_pushnumber(L, v.wall_av_power(plane_arg(L, 2, sim), body_arg(L, 3, sim, "argument #2 (body)", true)));
  return 1;
}

// s:wall_contact(plane, body): whether the plane acts on the body
int wall_contact(lua_State* L) {
  StepView& v = view_of(L);
  const SimState& sim = sim_of(L);
  lua_pushboolean(L, v.wall_contact(plane_arg(L, 2, sim), body_arg(L, 3, sim, "argument #2 (body)", false)));
  return 1;
}

// s:detached(body [, link]): particles outside the body's largest cluster
int detached(lua_State* L) {
  StepView& v = view_of(L);
  const int body = body_arg(L, 2, sim_of(L), "argument #1 (body)", false);
  const double link = lua_isnoneornil(L, 3) ? 2.0 : to_number(L, 3, "argument #2 (link, in lattice spacings)");
  if (!(link > 0)) throw OptionError("argument #2 (link) must be > 0");
  lua_pushinteger(L, static_cast<lua_Integer>(v.detached_particles(body, link)));
  return 1;
}

// s:cut_pairs(): pairs of particles of two bodies in contact that the
// compression-only contact has cut (they do not interact)
int cut_pairs(lua_State* L) {
  lua_pushinteger(L, static_cast<lua_Integer>(view_of(L).cut_contact_pairs().size()));
  return 1;
}

int count(lua_State* L) {
  lua_pushinteger(L, static_cast<lua_Integer>(view_of(L).particle_count(optional_body(L))));
  return 1;
}

int record(lua_State* L) {
  StepView& v = view_of(L);
  if (lua_type(L, 2) != LUA_TSTRING)
    throw OptionError("argument #1 must be the series name (a string), got " + type_name(L, 2));
  const std::string name = lua_tostring(L, 2);
  if (name.empty()) throw OptionError("the series name must not be empty");
  v.record(name, to_number(L, 3, "argument #2 (the value)"));
  return 0;
}

int stop(lua_State* L) {
  StepView& v = view_of(L);
  std::string reason = "stopped by the deck";
  if (!lua_isnoneornil(L, 2)) {
    if (lua_type(L, 2) != LUA_TSTRING) throw OptionError("argument #1 must be a reason (a string), got " + type_name(L, 2));
    reason = lua_tostring(L, 2);
  }
  v.stop(reason);
  return 0;
}

int view_field(lua_State* L) {
  const std::string key = lua_tostring(L, 2);
  if (key != "time" && key != "step" && key != "dt") return 0;
  const StepView& v = view_of(L);
  if (key == "time") lua_pushnumber(L, v.time());
  else if (key == "step") lua_pushinteger(L, static_cast<lua_Integer>(v.step()));
  else lua_pushnumber(L, v.dt());
  return 1;
}

int view_tostring(lua_State* L) {
  const ViewHandle& h = self(L);
  if (!h.view) lua_pushstring(L, "step view (expired)");
  else lua_pushfstring(L, "step view (step %I, t = %f)", static_cast<lua_Integer>(h.view->step()), h.view->time());
  return 1;
}

}  // namespace

void push_view(lua_State* L, int sim, StepView* view) { new_handle<ViewHandle>(L, view_type, view, sim); }

void register_step_view(lua_State* L) {
  static const luaL_Reg meta[] = {{"__tostring", guarded<"tostring", view_tostring>}, {nullptr, nullptr}};
  static const luaL_Reg methods[] = {
      {"kinetic_energy", guarded<"s:kinetic_energy", kinetic_energy>},
      {"internal_energy", guarded<"s:internal_energy", internal_energy>},
      {"total_energy", guarded<"s:total_energy", total_energy>},
      {"momentum", guarded<"s:momentum", momentum>},
      {"contact_force", guarded<"s:contact_force", contact_force>},
      {"wall_force", guarded<"s:wall_force", wall_force>},
      {"wall_heat", guarded<"s:wall_heat", wall_heat>},
      {"wall_contact", guarded<"s:wall_contact", wall_contact>},
      {"min", guarded<"s:min", reduce<Reduce::Min>>},
      {"max", guarded<"s:max", reduce<Reduce::Max>>},
      {"sum", guarded<"s:sum", reduce<Reduce::Sum>>},
      {"mean", guarded<"s:mean", reduce<Reduce::Mean>>},
      {"values", guarded<"s:values", values>},
      {"count", guarded<"s:count", count>},
      {"detached", guarded<"s:detached", detached>},
      {"cut_pairs", guarded<"s:cut_pairs", cut_pairs>},
      {"record", guarded<"s:record", record>},
      {"stop", guarded<"s:stop", stop>},
      {nullptr, nullptr}};
  define_type(L, view_type, "step view", meta, methods, view_field, {"dt", "step", "time"});
}

}  // namespace sphlua::lua
