// sim:plane{ name, point, normal, kind, slip, friction }: a rigid plane, which
// the engine models with mirror ghost particles (docs/contact.md): a wall
// that pushes and never pulls (kind = "wall", the default), a bonded wall
// that holds tension ("bonded") or a symmetry plane ("symmetry").
#include <cmath>

#include <fmt/format.h>

#include "bindings.hpp"
#include "boundary.hpp"
#include "context.hpp"
#include "convert.hpp"
#include "handles.hpp"
#include "options.hpp"

namespace sphlua::lua {

int sim_plane(lua_State* L) {
  SimState& sim = building_simulation(L, "sim:plane", "planes must be added",
                                      "expects one table of options: sim:plane{ name = ..., ... }");
  const int dim = sim.scene.dim;
  OptionReader opt(L, 2);

  PlaneSpec plane;
  plane.name = opt.required_string("name");
  if (plane.name.empty()) opt.fail("name", "must not be empty");
  for (const PlaneSpec& other : sim.scene.planes)
    if (other.name == plane.name) opt.fail("name", "'" + plane.name + "' is already used by another plane");
  const auto point = opt.vector("point", dim);
  if (!point) throw OptionError(fmt::format("missing required {} (a point of the plane, {} numbers)", opt.name("point"), dim));
  const auto normal = opt.vector("normal", dim);
  if (!normal) throw OptionError(fmt::format("missing required {} (pointing into the material, {} numbers)", opt.name("normal"), dim));
  if (std::hypot((*normal)[0], (*normal)[1], (*normal)[2]) == 0) opt.fail("normal", "must not be the zero vector");
  plane.point = *point;
  plane.normal = *normal;  // the engine normalises it
  // kind = "free-slip" | "no-slip" is the old spelling: the mirror that
  // always acts, tension included, with that slip. It keeps that meaning
  // (a "bonded" plane), so a deck written for it runs bitwise as before; a
  // plane given no kind is a compression-only "wall".
  enum class Kind { Wall, Bonded, Symmetry, LegacyFree, LegacyNoSlip };
  const Kind kind = opt.choice<Kind>("kind", {{"wall", Kind::Wall},
                                              {"bonded", Kind::Bonded},
                                              {"symmetry", Kind::Symmetry},
                                              {"free-slip", Kind::LegacyFree},
                                              {"no-slip", Kind::LegacyNoSlip}})
                        .value_or(Kind::Wall);
  const auto slip = opt.choice("slip", kPlaneSlipWords);
  switch (kind) {
    case Kind::Wall: plane.kind = PlaneKind::Wall; break;
    case Kind::Bonded: plane.kind = PlaneKind::Bonded; break;
    case Kind::Symmetry: plane.kind = PlaneKind::Symmetry; break;
    case Kind::LegacyFree:
    case Kind::LegacyNoSlip:
      if (slip)
        opt.fail("slip", "cannot be given with kind = \"free-slip\" or \"no-slip\" (the old spelling of a bonded plane's slip): "
                         "write kind = \"wall\" or \"bonded\" with slip = ...");
      plane.kind = PlaneKind::Bonded;
      plane.slip = kind == Kind::LegacyNoSlip ? PlaneSlip::NoSlip : PlaneSlip::Free;
      break;
  }
  if (slip) plane.slip = *slip;
  if (plane.kind == PlaneKind::Symmetry && plane.slip == PlaneSlip::NoSlip)
    opt.fail("slip", "must be free-slip on a symmetry plane (no-slip reverses the tangential velocity, which a symmetric "
                     "continuation does not): use kind = \"wall\" or \"bonded\" for a no-slip plane");
  // Coulomb friction of a free-slip wall (0: frictionless).
  plane.friction = opt.number("friction", 0.0, Range::non_negative());
  if (plane.friction > 0 && plane.slip == PlaneSlip::NoSlip)
    opt.fail("friction", "applies to a free-slip wall; a no-slip wall already holds its particles");
  if (plane.friction > 0 && plane.kind == PlaneKind::Symmetry)
    opt.fail("friction", "must be 0 on a symmetry plane (it is a plane of the body, not a surface it slides on)");
  opt.finish();

  const std::string site = where(L);
  sim.option_sites[fmt::format("planes[{}]", sim.scene.planes.size())] = site;
  sim.option_sites["planes." + plane.name] = site;
  sim.scene.planes.push_back(std::move(plane));
  return 0;
}

}  // namespace sphlua::lua
