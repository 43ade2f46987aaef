// Shapes: sph.segment/rectangle/box/disc/ring/cylinder/sphere/union/difference/
// predicate, and the + (union) and - (difference) operators on shape handles.
// Each handle remembers the dimension of simulation it can fill, so that a 2-D
// disc used in a 3-D simulation is refused by name instead of yielding nothing.
#include <cmath>
#include <mutex>

#include <fmt/format.h>

#include "bindings.hpp"
#include "boundary.hpp"
#include "context.hpp"
#include "convert.hpp"
#include "handles.hpp"
#include "options.hpp"

namespace sphlua::lua {

namespace {

int push_shape(lua_State* L, ShapePtr shape, int dim, std::string kind) {
  new_handle<ShapeHandle>(L, shape_type, std::move(shape), dim, std::move(kind));
  return 1;
}

OptionReader options_of(lua_State* L, const char* usage) {
  if (lua_gettop(L) != 1) throw OptionError(std::string("expects one table of options: ") + usage);
  return OptionReader(L, 1);
}

Vec3 required_vector(OptionReader& opt, const char* key, int max_len) {
  if (auto v = opt.vector(key, max_len)) return *v;
  throw OptionError(fmt::format("missing required {} (an array of {} numbers)", opt.name(key), max_len));
}

void require_ordered(const OptionReader& opt, const Vec3& lo, const Vec3& hi, int n) {
  for (int k = 0; k < n; ++k)
    if (!(lo[static_cast<std::size_t>(k)] < hi[static_cast<std::size_t>(k)]))
      opt.fail("max", fmt::format("must exceed 'min' in every coordinate (coordinate {}: min {} >= max {})", k + 1,
                                  number_text(lo[static_cast<std::size_t>(k)]),
                                  number_text(hi[static_cast<std::size_t>(k)])));
}

int segment(lua_State* L) {
  OptionReader opt = options_of(L, "sph.segment{ from = x0, to = x1 }");
  const double from = opt.required_number("from", {});
  const double to = opt.required_number("to", {});
  if (!(from < to)) opt.fail("to", "must exceed 'from' (" + number_text(from) + "), got " + number_text(to));
  opt.finish();
  return push_shape(L, make_segment(from, to), 1, "segment");
}

int box_like(lua_State* L, int dim, const char* kind, const char* usage) {
  OptionReader opt = options_of(L, usage);
  const Vec3 lo = required_vector(opt, "min", dim);
  const Vec3 hi = required_vector(opt, "max", dim);
  require_ordered(opt, lo, hi, dim);
  opt.finish();
  return push_shape(L, dim == 2 ? make_rectangle(lo, hi) : make_box(lo, hi), dim, kind);
}

int rectangle(lua_State* L) { return box_like(L, 2, "rectangle", "sph.rectangle{ min = {x, y}, max = {x, y} }"); }
int box(lua_State* L) { return box_like(L, 3, "box", "sph.box{ min = {x, y, z}, max = {x, y, z} }"); }

int disc(lua_State* L) {
  OptionReader opt = options_of(L, "sph.disc{ center = {x, y}, radius = r }");
  const Vec3 c = required_vector(opt, "center", 2);
  const double r = opt.required_number("radius", Range::positive());
  opt.finish();
  return push_shape(L, make_disc(c, r), 2, "disc");
}

int ring(lua_State* L) {
  OptionReader opt = options_of(L, "sph.ring{ center = {x, y}, inner = r1, outer = r2 }");
  const Vec3 c = required_vector(opt, "center", 2);
  const double inner = opt.required_number("inner", Range::non_negative());
  const double outer = opt.required_number("outer", Range::positive());
  if (!(inner < outer)) opt.fail("outer", "must exceed 'inner' (" + number_text(inner) + "), got " + number_text(outer));
  opt.finish();
  return push_shape(L, make_ring(c, inner, outer), 2, "ring");
}

int sphere(lua_State* L) {
  OptionReader opt = options_of(L, "sph.sphere{ center = {x, y, z}, radius = r }");
  const Vec3 c = required_vector(opt, "center", 3);
  const double r = opt.required_number("radius", Range::positive());
  opt.finish();
  return push_shape(L, make_sphere(c, r), 3, "sphere");
}

int cylinder(lua_State* L) {
  OptionReader opt = options_of(L, "sph.cylinder{ base = {x, y, z}, axis = {0, 0, 1}, radius = r, length = l }");
  const Vec3 base = required_vector(opt, "base", 3);
  Vec3 axis = required_vector(opt, "axis", 3);
  const double norm = std::hypot(axis[0], axis[1], axis[2]);
  if (norm == 0) opt.fail("axis", "must not be the zero vector");
  for (double& a : axis) a /= norm;  // the engine wants a unit axis; decks need not normalise
  const double r = opt.required_number("radius", Range::positive());
  const double length = opt.required_number("length", Range::positive());
  opt.finish();
  return push_shape(L, make_cylinder(base, axis, r, length), 3, "cylinder");
}

const ShapeHandle& shape_arg(lua_State* L, int index, const std::string& what) {
  return check_handle<ShapeHandle>(L, index, shape_type, what, "a shape (from sph.disc, sph.box, ...)");
}

std::string describe(const ShapeHandle& s) { return fmt::format("{}-D {}", s.dim, s.kind); }

void require_same_dim(const ShapeHandle& a, const ShapeHandle& b) {
  if (a.dim != b.dim) throw OptionError("cannot combine a " + describe(a) + " with a " + describe(b));
}

int union_of(lua_State* L) {
  OptionReader opt = options_of(L, "sph.union{ shape1, shape2, ... }");
  const long n = opt.positional_count();
  if (n < 1) throw OptionError("expects at least one shape: sph.union{ shape1, shape2, ... }");
  std::vector<ShapePtr> parts;
  int dim = 0;
  for (long i = 1; i <= n; ++i) {
    opt.push_positional(i);
    const ShapeHandle& s = shape_arg(L, -1, "element " + std::to_string(i));
    if (dim && s.dim != dim) throw OptionError(fmt::format("element {} is a {}, the first is {}-D", i, describe(s), dim));
    dim = s.dim;
    parts.push_back(s.shape);
    lua_pop(L, 1);
  }
  opt.finish();
  return push_shape(L, make_union(std::move(parts)), dim, "union");
}

int union_operator(lua_State* L) {
  const ShapeHandle& a = shape_arg(L, 1, "the left operand of +");
  const ShapeHandle& b = shape_arg(L, 2, "the right operand of +");
  require_same_dim(a, b);
  return push_shape(L, make_union({a.shape, b.shape}), a.dim, "union");
}

int difference_of(lua_State* L) {
  if (lua_gettop(L) != 2) throw OptionError("expects two shapes: sph.difference(a, b) is a minus b");
  const ShapeHandle& a = shape_arg(L, 1, "argument #1");
  const ShapeHandle& b = shape_arg(L, 2, "argument #2");
  require_same_dim(a, b);
  return push_shape(L, make_difference(a.shape, b.shape), a.dim, "difference");
}

int difference_operator(lua_State* L) {
  const ShapeHandle& a = shape_arg(L, 1, "the left operand of -");
  const ShapeHandle& b = shape_arg(L, 2, "the right operand of -");
  require_same_dim(a, b);
  return push_shape(L, make_difference(a.shape, b.shape), a.dim, "difference");
}

// The deck's inside(x, y, z), called by the engine during the lattice fill.
// It never throws (the fill may run in parallel): an error is parked in the
// context and raised by sim:body once lattice_fill returns.
struct LuaPredicate {
  DeckContext* ctx;
  int ref;           // registry reference to the function; lives as long as the state
  std::string site;  // "file:line: " of sph.predicate

  bool operator()(const Vec3& p) const {
    std::lock_guard<std::mutex> lock(ctx->callback_mutex);
    if (!ctx->callback_error.empty()) return false;
    try {
      lua_State* L = ctx->active;
      if (!L) {
        ctx->callback_error = site + "sph.predicate: 'inside' called while no deck code is running";
        return false;
      }
      if (!lua_checkstack(L, 6)) {
        ctx->callback_error = site + "sph.predicate: Lua stack exhausted";
        return false;
      }
      lua_rawgeti(L, LUA_REGISTRYINDEX, ref);
      for (double c : p) lua_pushnumber(L, c);
      std::string error = protected_call(L, 3, 1);
      if (!error.empty()) {
        ctx->callback_error = std::move(error);
        return false;
      }
      if (!lua_isboolean(L, -1)) {
        ctx->callback_error = site + "sph.predicate: 'inside' must return true or false, got " + type_name(L, -1);
        lua_pop(L, 1);
        return false;
      }
      const bool inside = lua_toboolean(L, -1);
      lua_pop(L, 1);
      return inside;
    } catch (const std::exception& e) {
      ctx->callback_error = site + "sph.predicate: " + e.what();
      return false;
    }
  }
};

int predicate(lua_State* L) {
  OptionReader opt =
      options_of(L, "sph.predicate{ min = {...}, max = {...}, inside = function(x, y, z) return ... end }");
  const Vec3 lo = required_vector(opt, "min", 3);
  const Vec3 hi = required_vector(opt, "max", 3);
  opt.push("min");
  const int dim = static_cast<int>(lua_rawlen(L, -1));
  lua_pop(L, 1);
  opt.push("max");
  const int dim_hi = static_cast<int>(lua_rawlen(L, -1));
  lua_pop(L, 1);
  if (dim != dim_hi) opt.fail("max", fmt::format("has {} components but 'min' has {}", dim_hi, dim));
  require_ordered(opt, lo, hi, dim);
  if (opt.push("inside") != LUA_TFUNCTION) {
    const std::string got = type_name(L, -1);
    lua_pop(L, 1);
    opt.fail("inside", "must be a function(x, y, z) returning true or false, got " + got);
  }
  opt.finish();
  DeckContext& ctx = DeckContext::get(L);
  const int ref = luaL_ref(L, LUA_REGISTRYINDEX);  // pops the function
  return push_shape(L, make_predicate(Bounds{lo, hi}, LuaPredicate{&ctx, ref, where(L)}), dim, "predicate");
}

int shape_gc(lua_State* L) {
  if (auto* s = test_handle<ShapeHandle>(L, 1, shape_type)) {
    s->~ShapeHandle();
    // No second destruction, even through debug.getmetatable outside the sandbox.
    lua_pushnil(L);
    lua_setmetatable(L, 1);
  }
  return 0;
}

int shape_tostring(lua_State* L) {
  lua_pushstring(L, ("shape (" + describe(shape_arg(L, 1, "argument #1")) + ")").c_str());
  return 1;
}

int shape_field(lua_State* L) {
  const ShapeHandle& s = shape_arg(L, 1, "argument #1");
  const std::string key = lua_tostring(L, 2);
  if (key == "dim") lua_pushinteger(L, s.dim);
  else if (key == "kind") lua_pushstring(L, s.kind.c_str());
  else return 0;
  return 1;
}

// shape:bounds() -> min, max (arrays of the shape's dimension)
int shape_bounds(lua_State* L) {
  const ShapeHandle& s = shape_arg(L, 1, "shape:bounds(): self");
  const Bounds b = s.shape->bounds();
  push_vector(L, b.lo, s.dim);
  push_vector(L, b.hi, s.dim);
  return 2;
}

}  // namespace

void register_geometry(lua_State* L, int sph) {
  static const luaL_Reg meta[] = {
      {"__gc", shape_gc},
      {"__tostring", guarded<"tostring", shape_tostring>},
      {"__add", guarded<"shape + shape", union_operator>},
      {"__sub", guarded<"shape - shape", difference_operator>},
      {nullptr, nullptr}};
  static const luaL_Reg methods[] = {{"bounds", guarded<"shape:bounds", shape_bounds>}, {nullptr, nullptr}};
  define_type(L, shape_type, "shape", meta, methods, shape_field, {"dim", "kind"});

  static const luaL_Reg functions[] = {
      {"segment", guarded<"sph.segment", segment>},
      {"rectangle", guarded<"sph.rectangle", rectangle>},
      {"box", guarded<"sph.box", box>},
      {"disc", guarded<"sph.disc", disc>},
      {"ring", guarded<"sph.ring", ring>},
      {"sphere", guarded<"sph.sphere", sphere>},
      {"cylinder", guarded<"sph.cylinder", cylinder>},
      {"union", guarded<"sph.union", union_of>},
      {"difference", guarded<"sph.difference", difference_of>},
      {"predicate", guarded<"sph.predicate", predicate>},
      {nullptr, nullptr}};
  lua_pushvalue(L, sph);
  luaL_setfuncs(L, functions, 0);
  lua_pop(L, 1);
}

}  // namespace sphlua::lua
