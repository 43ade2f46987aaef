// sim:body{ lattice = ... }: the lattice kind and its rotation (geometry/lattice.hpp).
#include <fmt/format.h>

#include "body_options.hpp"
#include "convert.hpp"

namespace sphlua::lua {

namespace {

LatticeKind kind_named(OptionReader& opt, const char* key, int dim) {
  if (dim == 2)
    return *opt.choice<LatticeKind>(key, {{"square", LatticeKind::Cubic}, {"hexagonal", LatticeKind::Hexagonal},
                                          {"shells", LatticeKind::Shells}});
  return *opt.choice<LatticeKind>(key, {{"cubic", LatticeKind::Cubic}, {"fcc", LatticeKind::Fcc}, {"hcp", LatticeKind::Hcp},
                                        {"shells", LatticeKind::Shells}});
}

// 2-D: degrees, counter-clockwise. 3-D: { axis = {x, y, z}, angle = degrees }
// or { ax, ay, az } (about the fixed x, then y, then z axis).
Rotation read_rotation(OptionReader& t, int dim) {
  lua_State* L = t.state();
  const int type = t.type("rotation");
  if (dim == 2) {
    if (type != LUA_TNUMBER)
      t.fail("rotation", "in 2-D is an angle in degrees (counter-clockwise), got " + [&] {
        t.push("rotation");
        std::string s = type_name(L, -1);
        lua_pop(L, 1);
        return s;
      }());
    return rotation_2d(*t.number("rotation"));
  }
  if (type != LUA_TTABLE)
    t.fail("rotation", "in 3-D is { axis = { x, y, z }, angle = degrees } or { ax, ay, az } (degrees about the "
                       "fixed x, then y, then z axis)");
  OptionReader r = t.table("rotation");
  Rotation m;
  if (r.given("axis") || r.given("angle")) {
    const auto axis = r.vector("axis", 3);
    if (!axis) r.fail("axis", "is required with angle (a vector { x, y, z })");
    const double angle = r.required_number("angle", {});
    if ((*axis)[0] == 0 && (*axis)[1] == 0 && (*axis)[2] == 0) r.fail("axis", "must not be the zero vector");
    m = rotation_axis_angle(*axis, angle);
  } else {
    if (r.positional_count() != 3)
      t.fail("rotation", "must be { axis = { x, y, z }, angle = degrees } or three angles { ax, ay, az }");
    double a[3];
    for (long i = 1; i <= 3; ++i) {
      r.push_positional(i);
      a[i - 1] = to_number(L, -1, fmt::format("{} component {}", t.name("rotation"), i));
      lua_pop(L, 1);
    }
    m = rotation_xyz(a[0], a[1], a[2]);
  }
  r.finish();
  lua_pop(L, 1);  // the rotation table
  return m;
}

}  // namespace

LatticeSpec read_lattice(OptionReader& opt, int dim, double dx) {
  LatticeSpec spec;
  spec.dx = dx;
  const int type = opt.type("lattice");
  if (type == LUA_TNIL) return spec;
  if (dim == 1) opt.fail("lattice", "does not apply in 1-D (the sites are dx apart along the segment)");
  const char* kinds = dim == 2 ? "\"square\", \"hexagonal\" or \"shells\"" : "\"cubic\", \"fcc\", \"hcp\" or \"shells\"";
  if (type == LUA_TSTRING) {
    spec.kind = kind_named(opt, "lattice", dim);
    return spec;
  }
  if (type != LUA_TTABLE)
    opt.fail("lattice", fmt::format("must be a kind ({}) or a table {{ kind = ..., rotation = ... }}", kinds));
  lua_State* L = opt.state();
  OptionReader t = opt.table("lattice");
  if (t.given("kind")) spec.kind = kind_named(t, "kind", dim);
  if (t.type("rotation") != LUA_TNIL) {
    spec.rotation = read_rotation(t, dim);
    spec.rotated = !is_identity(spec.rotation);
  }
  t.finish();
  lua_pop(L, 1);  // the lattice table
  return spec;
}

}  // namespace sphlua::lua
