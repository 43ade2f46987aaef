// sim:plane{ name, point, normal, kind, friction }: a rigid wall or symmetry plane,
// which the engine models with mirror ghost particles.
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
  plane.kind = opt.choice<PlaneKind>("kind", {{"free-slip", PlaneKind::FreeSlip}, {"no-slip", PlaneKind::NoSlip}})
                   .value_or(PlaneKind::FreeSlip);
  // Coulomb friction of a free-slip wall (0: frictionless).
  plane.friction = opt.number("friction", 0.0, Range::non_negative());
  if (plane.friction > 0 && plane.kind == PlaneKind::NoSlip)
    opt.fail("friction", "applies to a free-slip wall; a no-slip wall already holds its particles");
  opt.finish();

  const std::string site = where(L);
  sim.option_sites[fmt::format("planes[{}]", sim.scene.planes.size())] = site;
  sim.option_sites["planes." + plane.name] = site;
  sim.scene.planes.push_back(std::move(plane));
  return 0;
}

}  // namespace sphlua::lua
