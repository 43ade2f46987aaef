// sph.material{ name, rho0, eos = {...}, strength = {...} } -> material handle.
#include <initializer_list>
#include <limits>

#include "bindings.hpp"
#include "boundary.hpp"
#include "context.hpp"
#include "convert.hpp"
#include "handles.hpp"
#include "options.hpp"

namespace sphlua::lua {

namespace {

// Which kinds a key belongs to, so that a key of another kind gets a precise
// message ("applies to kind 'tait' only") instead of a did-you-mean among this
// kind's keys.
struct KeyOwner {
  const char* key;
  std::initializer_list<const char*> kinds;
};

void refuse_foreign_keys(const OptionReader& opt, std::initializer_list<KeyOwner> owners, const std::string& kind) {
  for (const KeyOwner& o : owners) {
    if (!opt.given(o.key)) continue;
    bool mine = false;
    std::string kinds;
    for (const char* k : o.kinds) {
      mine = mine || kind == k;
      kinds += (kinds.empty() ? "'" : ", '") + std::string(k) + "'";
    }
    if (!mine)
      opt.fail(o.key, "applies to kind" + std::string(o.kinds.size() > 1 ? "s " : " ") + kinds + " only, this one is '" +
                          kind + "'");
  }
}

EosSpec read_eos(OptionReader& eos) {
  EosSpec spec;
  const auto kind = eos.choice<EosKind>("kind", {{"linear", EosKind::Linear},
                                                 {"mie-grueneisen", EosKind::MieGruneisen},
                                                 {"tait", EosKind::Tait},
                                                 {"ideal-gas", EosKind::IdealGas}});
  if (!kind) throw OptionError("missing required " + eos.name("kind") + " ('linear', 'mie-grueneisen', 'tait' or 'ideal-gas')");
  spec.kind = *kind;
  refuse_foreign_keys(eos,
                      {{"K", {"linear"}},
                       {"C", {"mie-grueneisen"}},
                       {"S", {"mie-grueneisen"}},
                       {"Gamma", {"mie-grueneisen"}},
                       {"tension", {"mie-grueneisen"}},
                       {"c0", {"tait"}},
                       {"gamma", {"tait", "ideal-gas"}}},
                      *eos.string("kind"));
  switch (spec.kind) {
    case EosKind::Linear: spec.K = eos.required_number("K", Range::positive()); break;
    case EosKind::MieGruneisen:
      spec.C = eos.required_number("C", Range::positive());
      spec.S = eos.required_number("S", Range::non_negative());
      spec.Gamma = eos.required_number("Gamma", Range::non_negative());
      spec.tension = eos.choice<MgTension>("tension", {{"linear", MgTension::Linear}, {"cubic", MgTension::Cubic}})
                         .value_or(MgTension::Linear);
      break;
    case EosKind::Tait:
      spec.c0 = eos.required_number("c0", Range::positive());
      spec.gamma = eos.required_number("gamma", Range::at_least(1));
      break;
    case EosKind::IdealGas:
      spec.gamma = eos.required_number("gamma", Range{1.0, std::numeric_limits<double>::infinity(), true, false});
      break;
  }
  eos.finish();
  return spec;
}

void read_johnson_cook(OptionReader& t, JohnsonCookSpec& jc) {
  jc.A = t.required_number("A", Range::positive());
  jc.B = t.required_number("B", Range::non_negative());
  jc.n = t.required_number("n", Range::positive());
  jc.C = t.number("C", jc.C, Range::non_negative());
  jc.epsdot0 = t.number("epsdot0", jc.epsdot0, Range::positive());
  // Thermal softening only with a heat capacity: T = T_room + e / cv.
  jc.cv = t.number("cv", jc.cv, Range::non_negative());
  jc.T_room = t.number("T_room", jc.T_room, Range::positive());
  jc.m = t.number("m", jc.m, Range::positive());
  const auto melt = t.number("T_melt", Range::positive());
  if (jc.cv > 0) {
    if (!melt) throw OptionError("missing required " + t.name("T_melt") + " (thermal softening is on: cv > 0)");
    if (!(*melt > jc.T_room))
      t.fail("T_melt", "must exceed T_room (" + number_text(jc.T_room) + "), got " + number_text(*melt));
  }
  jc.T_melt = melt.value_or(jc.T_melt);
}

StrengthSpec read_strength(OptionReader& strength) {
  StrengthSpec spec;
  const auto kind = strength.choice<StrengthKind>("kind", {{"none", StrengthKind::None},
                                                           {"elastic", StrengthKind::Elastic},
                                                           {"von-mises", StrengthKind::VonMises},
                                                           {"johnson-cook", StrengthKind::JohnsonCook}});
  if (!kind)
    throw OptionError("missing required " + strength.name("kind") + " ('elastic', 'von-mises' or 'johnson-cook')");
  spec.kind = *kind;
  const std::initializer_list<const char*> jc = {"johnson-cook"};
  refuse_foreign_keys(strength,
                      {{"mu", {"elastic", "von-mises", "johnson-cook"}},
                       {"yield", {"von-mises"}},
                       {"hardening", {"von-mises"}},
                       {"A", jc}, {"B", jc}, {"n", jc}, {"C", jc}, {"epsdot0", jc},
                       {"m", jc}, {"T_room", jc}, {"T_melt", jc}, {"cv", jc}},
                      *strength.string("kind"));
  if (spec.kind != StrengthKind::None) spec.mu = strength.required_number("mu", Range::positive());
  if (spec.kind == StrengthKind::VonMises) {
    spec.yield = strength.required_number("yield", Range::positive());
    spec.hardening = strength.number("hardening", 0.0, Range::non_negative());
  }
  if (spec.kind == StrengthKind::JohnsonCook) read_johnson_cook(strength, spec.jc);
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
    if (spec.eos.kind == EosKind::IdealGas && spec.strength.kind != StrengthKind::None)
      opt.fail("strength", "must be absent: an ideal gas has no strength");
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
