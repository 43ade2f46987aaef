// sph.material{ name, rho0, eos = {...}, strength = {...} } -> material handle.
// The kinds and their parameters are the engine's registered models
// (models/registry.hpp): this file knows none of them by name.
#include <map>
#include <set>

#include "bindings.hpp"
#include "boundary.hpp"
#include "context.hpp"
#include "convert.hpp"
#include "handles.hpp"
#include "model_params.hpp"
#include "models/registry.hpp"
#include "options.hpp"

namespace sphlua::lua {

namespace {

// A key another kind of the family takes gets a precise message ("applies
// to kind 'tait' only") instead of a did-you-mean among this kind's keys.
template <class Model>
void refuse_foreign_keys(const OptionReader& opt, const std::vector<Model>& models, const Model& mine) {
  std::set<std::string> own;
  for (const auto& p : mine.params) own.insert(p.key);
  std::map<std::string, std::vector<std::string>> owners;
  for (const auto& m : models)
    for (const auto& p : m.params) owners[p.key].push_back(m.kind);
  for (const auto& [key, kinds] : owners) {
    if (own.count(key) || !opt.given(key.c_str())) continue;
    std::string list;
    for (const auto& k : kinds) list += (list.empty() ? "'" : ", '") + k + "'";
    opt.fail(key.c_str(), "applies to kind" + std::string(kinds.size() > 1 ? "s " : " ") + list + " only, this one is '" +
                              mine.kind + "'");
  }
}

template <class Model>
const Model& read_kind(OptionReader& t, const std::vector<Model>& models, const char* family) {
  std::vector<std::string> kinds;
  for (const auto& m : models) kinds.emplace_back(m.kind);
  const auto kind = t.one_of("kind", kinds);
  if (!kind) {
    std::string list;
    for (const auto& k : kinds) list += (list.empty() ? "'" : ", '") + k + "'";
    throw OptionError("missing required " + t.name("kind") + " (" + family + ": " + list + ")");
  }
  for (const auto& m : models)
    if (*kind == m.kind) return m;
  throw OptionError("unknown " + t.name("kind"));
}

EosSpec read_eos(OptionReader& eos, const std::string& material) {
  const EosModel& model = read_kind(eos, eos_models(), "an equation of state");
  refuse_foreign_keys(eos, eos_models(), model);
  EosSpec spec;
  spec.kind = model.kind;
  spec.params = read_params(eos, model.params, "material '" + material + "', " + model.title + " EOS");
  eos.finish();
  return spec;
}

StrengthSpec read_strength(OptionReader& strength, const std::string& material) {
  const StrengthModel& model = read_kind(strength, strength_models(), "a strength model");
  refuse_foreign_keys(strength, strength_models(), model);
  StrengthSpec spec;
  spec.kind = model.kind;
  spec.params = read_params(strength, model.params, "material '" + material + "', " + model.title + " strength");
  if (model.check) {
    std::string key;
    const std::string why = model.check(spec.params, &key);
    if (!why.empty()) strength.fail(key.c_str(), why);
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
    throw OptionError("missing required option 'eos' (a table { kind = " + eos_kinds() + ", ... })");
  OptionReader eos = opt.table("eos");
  spec.eos = read_eos(eos, spec.name);

  if (opt.has("strength")) {
    OptionReader strength = opt.table("strength");
    spec.strength = read_strength(strength, spec.name);
    if (!find_eos(spec.eos.kind)->takes_strength && spec.strength.any())
      opt.fail("strength", std::string("must be absent: a material with the ") + find_eos(spec.eos.kind)->title +
                               " EOS has no strength");
  }
  opt.finish();
  for (const auto& w : material_warnings(spec.rho0, *find_eos(spec.eos.kind), spec.eos.params,
                                         *find_strength(spec.strength.kind), spec.strength.params))
    ctx.warn(L, "sph.material '" + spec.name + "': " + w);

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
