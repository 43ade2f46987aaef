// sph.material{ name, rho0, eos = {...}, strength = {...} } -> material handle.
#include <initializer_list>

#include "bindings.hpp"
#include "boundary.hpp"
#include "context.hpp"
#include "convert.hpp"
#include "handles.hpp"
#include "options.hpp"

namespace sphlua::lua {

namespace {

// A key that is valid only for another kind gets a precise message instead of
// a did-you-mean among this kind's keys.
void refuse_keys_of(const OptionReader& opt, std::initializer_list<const char*> keys, const char* owner,
                    const std::string& this_kind) {
  for (const char* key : keys)
    if (opt.given(key))
      opt.fail(key, std::string("applies to kind '") + owner + "' only, this one is '" + this_kind + "'");
}

EosSpec read_eos(OptionReader& eos) {
  EosSpec spec;
  const auto kind = eos.choice<EosKind>("kind", {{"linear", EosKind::Linear},
                                                 {"mie-grueneisen", EosKind::MieGruneisen}});
  if (!kind) throw OptionError("missing required " + eos.name("kind") + " ('linear' or 'mie-grueneisen')");
  spec.kind = *kind;
  if (spec.kind == EosKind::Linear) {
    refuse_keys_of(eos, {"C", "S", "Gamma", "tension"}, "mie-grueneisen", "linear");
    spec.K = eos.required_number("K", Range::positive());
  } else {
    refuse_keys_of(eos, {"K"}, "linear", "mie-grueneisen");
    spec.C = eos.required_number("C", Range::positive());
    spec.S = eos.required_number("S", Range::non_negative());
    spec.Gamma = eos.required_number("Gamma", Range::non_negative());
    spec.tension = eos.choice<MgTension>("tension", {{"linear", MgTension::Linear}, {"cubic", MgTension::Cubic}})
                       .value_or(MgTension::Linear);
  }
  eos.finish();
  return spec;
}

StrengthSpec read_strength(OptionReader& strength) {
  StrengthSpec spec;
  const auto kind = strength.choice<StrengthKind>(
      "kind", {{"none", StrengthKind::None}, {"elastic", StrengthKind::Elastic}, {"von-mises", StrengthKind::VonMises}});
  if (!kind) throw OptionError("missing required " + strength.name("kind") + " ('elastic' or 'von-mises')");
  spec.kind = *kind;
  if (spec.kind == StrengthKind::None) {
    refuse_keys_of(strength, {"mu", "yield"}, "elastic' or 'von-mises", "none");
  } else {
    spec.mu = strength.required_number("mu", Range::positive());
    if (spec.kind == StrengthKind::VonMises)
      spec.yield = strength.required_number("yield", Range::positive());
    else
      refuse_keys_of(strength, {"yield"}, "von-mises", "elastic");
  }
  strength.finish();
  return spec;
}

int material(lua_State* L) {
  DeckContext& ctx = DeckContext::get(L);
  if (lua_gettop(L) != 1) throw OptionError("expects one table of options: sph.material{ name = ..., ... }");
  OptionReader opt(L, 1);
  MaterialSpec spec;
  spec.name = opt.required_string("name");
  if (spec.name.empty()) opt.fail("name", "must not be empty");
  for (const auto& m : ctx.materials)
    if (m.spec.name == spec.name)
      opt.fail("name", "'" + spec.name + "' is already used by the material declared at " + site_name(m.site));
  spec.rho0 = opt.required_number("rho0", Range::positive());

  if (!opt.has("eos"))
    throw OptionError("missing required option 'eos' (a table { kind = 'linear' | 'mie-grueneisen', ... })");
  OptionReader eos = opt.table("eos");
  spec.eos = read_eos(eos);

  if (opt.has("strength")) {
    OptionReader strength = opt.table("strength");
    spec.strength = read_strength(strength);
  }
  opt.finish();

  const int id = static_cast<int>(ctx.materials.size());
  ctx.materials.push_back({std::move(spec), where(L)});
  new_handle<MaterialHandle>(L, material_type, id);
  return 1;
}

int material_tostring(lua_State* L) {
  const auto& h = check_handle<MaterialHandle>(L, 1, material_type, "argument #1", "a material");
  const auto& m = DeckContext::get(L).materials.at(static_cast<std::size_t>(h.id)).spec;
  lua_pushstring(L, ("material '" + m.name + "'").c_str());
  return 1;
}

int material_field(lua_State* L) {
  const auto& h = check_handle<MaterialHandle>(L, 1, material_type, "argument #1", "a material");
  const auto& m = DeckContext::get(L).materials.at(static_cast<std::size_t>(h.id)).spec;
  const std::string key = lua_tostring(L, 2);
  if (key == "name") lua_pushstring(L, m.name.c_str());
  else if (key == "rho0") lua_pushnumber(L, m.rho0);
  else return 0;
  return 1;
}

}  // namespace

void register_materials(lua_State* L, int sph) {
  static const luaL_Reg meta[] = {{"__tostring", guarded<"tostring", material_tostring>}, {nullptr, nullptr}};
  define_type(L, material_type, "material", meta, nullptr, material_field, {"name", "rho0"});
  lua_pushcfunction(L, (guarded<"sph.material", material>));
  lua_setfield(L, sph, "material");
}

}  // namespace sphlua::lua
