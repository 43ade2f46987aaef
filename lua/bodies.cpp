// sim:body{ name, material, shape, dx, lattice, velocity, rho, e, p, T, fixed,
// origin, order }: fills a body with the lattice points of its shape and
// gives them their initial velocity and thermodynamic state.
#include <cmath>

#include <fmt/format.h>

#include "bindings.hpp"
#include "body_options.hpp"
#include "boundary.hpp"
#include "context.hpp"
#include "convert.hpp"
#include "handles.hpp"
#include "options.hpp"
#include "resources.hpp"
#include "sandbox.hpp"

namespace sphlua::lua {

namespace {

template <class T>
T& required_handle(OptionReader& opt, lua_State* L, const char* key, const char* type, const char* display) {
  if (opt.push(key) == LUA_TNIL) throw OptionError("missing required " + opt.name(key) + " (" + display + ")");
  T& h = check_handle<T>(L, -1, type, opt.name(key), display);
  lua_pop(L, 1);  // the option table keeps the handle alive
  return h;
}

int material_slot(DeckContext& ctx, SimState& sim, int material_id) {
  if (auto it = sim.material_slot.find(material_id); it != sim.material_slot.end()) return it->second;
  const int slot = static_cast<int>(sim.scene.materials.size());
  const MaterialEntry& m = ctx.materials.at(static_cast<std::size_t>(material_id));
  sim.scene.materials.push_back(m.spec);
  sim.material_slot.emplace(material_id, slot);
  sim.option_sites[fmt::format("materials[{}]", slot)] = m.site;
  sim.option_sites["materials." + m.spec.name] = m.site;
  return slot;
}

// velocity(x, y, z) -> vx, vy, vz at one site; the function is at `fn`.
Vec3 velocity_at(lua_State* L, int fn, const Vec3& x, int dim, const OptionReader& opt) {
  if (!lua_checkstack(L, 8)) throw OptionError("Lua stack exhausted");
  Vec3 v{0, 0, 0};
  lua_pushvalue(L, fn);
  for (double c : x) lua_pushnumber(L, c);
  const std::string error = protected_call(L, 3, 3);
  if (!error.empty()) throw DeckError(ErrorKind::Script, error);
  for (int k = 0; k < 3; ++k) {
    const int index = -3 + k;
    if (lua_isnil(L, index)) {
      if (k == 0) opt.fail("velocity", "function returned nothing; it must return vx[, vy, vz]");
      continue;
    }
    const double c = to_number(L, index, fmt::format("component {} returned by the 'velocity' function", k + 1));
    if (k >= dim && c != 0)
      opt.fail("velocity", fmt::format("function returned a non-zero component {} in a {}-D simulation", k + 1, dim));
    v[static_cast<std::size_t>(k)] = c;
  }
  lua_pop(L, 3);
  return v;
}

}  // namespace

int sim_body(lua_State* L) {
  SimState& sim = building_simulation(L, "sim:body", "bodies must be added",
                                      "expects one table of options: sim:body{ name = ..., ... }");
  DeckContext& ctx = DeckContext::get(L);
  const int dim = sim.scene.dim;
  OptionReader opt(L, 2);

  BodySpec body;
  body.name = opt.required_string("name");
  if (body.name.empty()) opt.fail("name", "must not be empty");
  for (std::size_t i = 0; i < sim.scene.bodies.size(); ++i)
    if (sim.scene.bodies[i].name == body.name)
      opt.fail("name", "'" + body.name + "' is already used by the body added at " + site_name(sim.body_sites[i]));
  const auto& material = required_handle<MaterialHandle>(opt, L, "material", material_type, "a material from sph.material");
  const auto& shape = required_handle<ShapeHandle>(opt, L, "shape", shape_type, "a shape (from sph.disc, sph.box, ...)");
  if (shape.dim != dim)
    opt.fail("shape", fmt::format("is a {}-D {}, but the simulation has dim = {}", shape.dim, shape.kind, dim));
  body.dx = opt.required_number("dx", Range::positive());
  body.fixed = opt.boolean("fixed").value_or(false);
  const auto origin = opt.vector("origin", dim);
  // Storage order of the body's particles: the lattice's (x fastest), or a
  // fixed pseudo-random permutation of it (benchmarks and tests of
  // reorder_every; the deck's results do not depend on it beyond round-off).
  const bool shuffled = opt.choice<bool>("order", {{"lattice", false}, {"shuffled", true}}).value_or(false);
  const LatticeSpec lattice = read_lattice(opt, dim, body.dx);
  const MaterialSpec& material_spec = ctx.materials.at(static_cast<std::size_t>(material.id)).spec;

  Vec3 velocity{0, 0, 0};
  int velocity_fn = 0;
  switch (opt.push("velocity")) {
    case LUA_TNIL: lua_pop(L, 1); break;
    case LUA_TFUNCTION: velocity_fn = lua_gettop(L); break;  // stays on the stack for the calls
    case LUA_TTABLE:
      velocity = to_vector(L, -1, dim, opt.name("velocity"));
      lua_pop(L, 1);
      break;
    default: {
      const std::string got = type_name(L, -1);
      opt.fail("velocity", fmt::format("must be an array of 1 to {} numbers or a function(x, y, z), got {}", dim, got));
    }
  }
  // Read after velocity: their functions stay on the stack above its function.
  const StateOptions state = read_state(opt, L, material_spec);
  opt.finish();  // before the fill: a typo must not wait for a million predicate calls
  if (const Sandbox* sandbox = Sandbox::of(L)) {
    const Bounds b = shape.shape->bounds();
    double sites = 1;  // lattice sites the fill tests, within one per axis
    for (int d = 0; d < dim; ++d) sites *= std::floor((b.hi[d] - b.lo[d]) / body.dx) + 2;
    sites *= std::pow(body.dx, dim) / lattice_site_volume(lattice.kind, dim, body.dx);
    sandbox->check_particles(sites, where(L) + "sim:body: body '" + body.name + "': ");
  }
  // Before the fill: a body too big for the machine is refused, not allocated.
  // shells are centred on the origin, by default the centre of the shape's bounds
  const Bounds bounds = shape.shape->bounds();
  Vec3 centre{0, 0, 0};
  for (int d = 0; d < dim; ++d) centre[d] = 0.5 * (bounds.lo[d] + bounds.hi[d]);
  const Vec3 anchor = origin ? *origin : (lattice.kind == LatticeKind::Shells ? centre : bounds.lo);
  FillEstimate estimate = estimate_fill(*shape.shape, dim, body.dx, anchor);
  const double sites_per_cell = std::pow(body.dx, dim) / lattice_site_volume(lattice.kind, dim, body.dx);
  estimate.sites *= sites_per_cell;
  estimate.particles *= sites_per_cell;
  check_body_bounds(ctx, sim, body.name, estimate, shape.kind == "predicate");

  {
    ActiveThread active(ctx, L);  // predicate shapes call back into Lua on this thread
    ctx.callback_error.clear();
    const bool plain_lattice = lattice.kind == LatticeKind::Cubic && !lattice.rotated;
    if (ctx.config.dry_run && plain_lattice) {
      // Counted, not filled: one sample particle stands for the body (the
      // velocity function still sees every site, for its errors).
      body.count = 0;
      lattice_visit(*shape.shape, dim, body.dx, anchor, [&](const Vec3& p) {
        if (!ctx.callback_error.empty()) return;
        const Vec3 v = velocity_fn ? velocity_at(L, velocity_fn, p, dim, opt) : velocity;
        if (body.count++ == 0) {
          body.x.assign(1, p);
          body.v.assign(1, v);
        }
      });
    } else {
      body.x = lattice_fill(*shape.shape, dim, lattice, anchor);
    }
  }
  if (!ctx.callback_error.empty()) {
    const std::string error = std::move(ctx.callback_error);
    ctx.callback_error.clear();
    throw DeckError(ErrorKind::Script, error);
  }
  if (body.x.empty())
    throw OptionError("body '" + body.name + "': the shape holds no particle at dx = " + number_text(body.dx) +
                      " (is the shape smaller than dx, or is its predicate never true?)");

  if (body.count < 0) {  // filled (a counted body already has its sample's velocity)
    if (shuffled) shuffle_points(body.x, 0x5eed0000u + static_cast<std::uint64_t>(sim.scene.bodies.size()));
    if (velocity_fn) {
      body.v.resize(body.x.size());
      for (std::size_t i = 0; i < body.x.size(); ++i) body.v[i] = velocity_at(L, velocity_fn, body.x[i], dim, opt);
    } else {
      body.v.assign(body.x.size(), velocity);
    }
  }
  evaluate_state(L, state, material_spec, body, opt);
  if (lattice.kind != LatticeKind::Cubic) {
    body.site_volume = lattice_site_volume(lattice.kind, dim, body.dx);
    body.h_spacing = lattice_equivalent_spacing(lattice.kind, dim, body.dx);
  }
  body.rotated_lattice = lattice.rotated || lattice.kind != LatticeKind::Cubic;
  body.material = material_slot(ctx, sim, material.id);

  const int index = static_cast<int>(sim.scene.bodies.size());
  const std::string site = where(L);
  sim.option_sites[fmt::format("bodies[{}]", index)] = site;
  sim.option_sites["bodies." + body.name] = site;
  sim.body_sites.push_back(site);
  sim.scene.bodies.push_back(std::move(body));
  new_handle<BodyHandle>(L, body_type, sim.id, index);
  return 1;
}

}  // namespace sphlua::lua
