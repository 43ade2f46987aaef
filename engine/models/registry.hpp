// The models a deck can name, each declared once by its own file: the
// equations of state, the strength models and the optional passes. A
// declaration carries the deck name, the parameter schema
// (models/parameters.hpp), the checks beyond the ranges, what --dry-run
// prints, and the factories of its passes for each dimension; the Lua
// reader, the engine's checks, the error messages, the option tables of the
// docs (sphlua --list-models, docs/models.md) and the fuzzer's dictionary
// all come from it. The built-in models are listed in models/builtin.cpp,
// one registration line each; a host or a test adds its own with
// register_eos(), register_strength() or register_pass() before it builds a
// simulation (registration is not meant to race with running simulations).
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "models/parameters.hpp"
#include "pipeline/stage.hpp"

namespace sphlua {

template <int D>
class Pass;
struct SceneSpec;

// p and the isentropic dp/drho at (rho, e).
struct EosValue {
  double p;
  double dpdrho;
};

// What a material's point passes are built from.
struct MaterialPassArgs {
  std::string material;       // its name, for the pass names
  const ModelParams* params;  // the model's checked parameters
  double rho0;
  double mu;                  // shear modulus (0 without strength): the EOS pass's sound speed
  std::vector<int> idx;       // the material's particles
  bool plane_stress;          // 2-D plane stress (physics/plane_stress.hpp)
};

template <int D>
using MaterialPassFactory = std::unique_ptr<Pass<D>> (*)(const MaterialPassArgs&);

struct EosModel {
  const char* kind;     // the deck's name: eos = { kind = "..." }
  const char* title;    // as --dry-run and the docs name it
  const char* summary;  // one line for the docs
  std::vector<ParamSpec> params;
  bool takes_strength = true;  // false: a material with this EOS has no strength (a gas)
  EosValue (*value)(const ModelParams&, double rho0, double rho, double e);
  // e at density rho for pressure p, where the EOS can be inverted (an initial state given by pressure)
  // (none: the pressure cannot set e, or not with these parameters)
  std::optional<double> (*energy_for_pressure)(const ModelParams&, double rho0, double rho, double p) = nullptr;
  // rho for pressure p, where p depends on the density alone (then p sets rho, not e)
  std::optional<double> (*density_for_pressure)(const ModelParams&, double rho0, double p) = nullptr;
  MaterialPassFactory<1> pass1;
  MaterialPassFactory<2> pass2;
  MaterialPassFactory<3> pass3;
};

struct StrengthModel {
  const char* kind;
  const char* title;
  const char* summary;
  std::vector<ParamSpec> params;  // with mu, the shear modulus, for every model but "none"
  // Checks across parameters, after their ranges; "" when fine, else the message (and the key in *key).
  std::string (*check)(const ModelParams&, std::string* key) = nullptr;
  // The temperature the model defines, T = T_room + e / cv, if it defines one with these parameters.
  std::optional<Thermal> (*thermal)(const ModelParams&) = nullptr;
  // A material with this model is a solid: the bands its rho0 and its shear
  // wave speed sqrt(mu / rho0) plausibly fall in (material_warnings()).
  // "none" (a fluid) has neither.
  std::optional<Plausible> density = kSolidDensity;
  std::optional<Plausible> shear_wave_speed = kSolidShearWaveSpeed;
  MaterialPassFactory<1> pass1 = nullptr;  // null: no pass ("none")
  MaterialPassFactory<2> pass2 = nullptr;
  MaterialPassFactory<3> pass3 = nullptr;
};

// An optional pass a deck enables with sph.simulation{ <name> = { params } }:
// it runs at the end of its stage, in the order the deck's options list them.
template <int D>
using OptionalPassFactory = std::unique_ptr<Pass<D>> (*)(const ModelParams&, const SceneSpec&);
struct PassModel {
  const char* name;
  const char* summary;
  std::vector<ParamSpec> params;
  Stage stage;
  // Refusals that need the scene (an effect it lacks); "" when fine.
  std::string (*check)(const ModelParams&, const SceneSpec&) = nullptr;
  OptionalPassFactory<1> pass1;
  OptionalPassFactory<2> pass2;
  OptionalPassFactory<3> pass3;
};

const std::vector<EosModel>& eos_models();
const std::vector<StrengthModel>& strength_models();
const std::vector<PassModel>& pass_models();
// The model of that name, or null.
const EosModel* find_eos(const std::string& kind);
const StrengthModel* find_strength(const std::string& kind);
const PassModel* find_pass(const std::string& name);
// "'linear', 'mie-grueneisen', ..." for messages.
std::string eos_kinds();
std::string strength_kinds();

// Extensions (hosts, tests): a kind or name already known is refused (std::invalid_argument).
void register_eos(EosModel m);
void register_strength(StrengthModel m);
void register_pass(PassModel m);

template <int D>
MaterialPassFactory<D> pass_for(const EosModel& m) {
  if constexpr (D == 1) return m.pass1;
  else if constexpr (D == 2) return m.pass2;
  else return m.pass3;
}
template <int D>
MaterialPassFactory<D> pass_for(const StrengthModel& m) {
  if constexpr (D == 1) return m.pass1;
  else if constexpr (D == 2) return m.pass2;
  else return m.pass3;
}
template <int D>
OptionalPassFactory<D> pass_for(const PassModel& m) {
  if constexpr (D == 1) return m.pass1;
  else if constexpr (D == 2) return m.pass2;
  else return m.pass3;
}

// What looks like a unit slip in a material's checked numbers, one warning
// each (models/parameters.hpp, Plausible): a parameter of its EOS or
// strength model outside its band; for a solid (a strength model's density
// and shear_wave_speed) rho0 outside a solid's densities, and, where rho0
// and mu each look right, sqrt(mu / rho0) outside a solid's shear wave
// speeds. The values are valid: the run goes on.
std::vector<std::string> material_warnings(double rho0, const EosModel& eos, const ModelParams& eos_params,
                                           const StrengthModel& strength, const ModelParams& strength_params);

// "K 1e+09, tension linear": a model's parameters as --dry-run prints them.
std::string params_text(const std::vector<ParamSpec>& schema, const ModelParams& p);

}  // namespace sphlua
