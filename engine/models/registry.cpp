#include "models/registry.hpp"

#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>

namespace sphlua {

std::vector<EosModel> builtin_eos();
std::vector<StrengthModel> builtin_strength();
std::vector<PassModel> builtin_passes();

namespace {

// The lists, made on first use from the built-in models; extensions append.
// Readers get a reference to a list that only grows by registration, which
// hosts do before they build simulations.
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::vector<EosModel>& eos_list() {
  static std::vector<EosModel> v = builtin_eos();
  return v;
}
std::vector<StrengthModel>& strength_list() {
  static std::vector<StrengthModel> v = builtin_strength();
  return v;
}
std::vector<PassModel>& pass_list() {
  static std::vector<PassModel> v = builtin_passes();
  return v;
}

template <class M>
std::string names(const std::vector<M>& v) {
  std::string s;
  for (const auto& m : v) s += (s.empty() ? "'" : ", '") + std::string(m.kind) + "'";
  return s;
}

std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

const std::vector<EosModel>& eos_models() { return eos_list(); }
const std::vector<StrengthModel>& strength_models() { return strength_list(); }
const std::vector<PassModel>& pass_models() { return pass_list(); }

const EosModel* find_eos(const std::string& kind) {
  for (const auto& m : eos_list())
    if (kind == m.kind) return &m;
  return nullptr;
}
const StrengthModel* find_strength(const std::string& kind) {
  for (const auto& m : strength_list())
    if (kind == m.kind) return &m;
  return nullptr;
}
const PassModel* find_pass(const std::string& name) {
  for (const auto& m : pass_list())
    if (name == m.name) return &m;
  return nullptr;
}

std::string eos_kinds() { return names(eos_list()); }
std::string strength_kinds() { return names(strength_list()); }

void register_eos(EosModel m) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  if (find_eos(m.kind)) throw std::invalid_argument(std::string("an EOS of kind '") + m.kind + "' is registered already");
  eos_list().push_back(std::move(m));
}
void register_strength(StrengthModel m) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  if (find_strength(m.kind))
    throw std::invalid_argument(std::string("a strength model of kind '") + m.kind + "' is registered already");
  strength_list().push_back(std::move(m));
}
void register_pass(PassModel m) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  if (find_pass(m.name)) throw std::invalid_argument(std::string("a pass named '") + m.name + "' is registered already");
  pass_list().push_back(std::move(m));
}

std::vector<std::string> material_warnings(double rho0, const EosModel& eos, const ModelParams& eos_params,
                                           const StrengthModel& strength, const ModelParams& strength_params) {
  std::vector<std::string> out = implausible_params(eos.params, eos_params);
  for (auto& w : implausible_params(strength.params, strength_params)) out.push_back(std::move(w));
  bool rho0_looks_right = true;
  if (strength.density) {
    std::string w = implausibility("rho0", "kg/m^3", *strength.density, rho0);
    rho0_looks_right = w.empty();
    if (!w.empty()) out.push_back(std::move(w));
  }
  const auto mu = strength_params.numbers.find("mu");
  if (!strength.shear_wave_speed || mu == strength_params.numbers.end() || !rho0_looks_right) return out;
  for (const auto& spec : strength.params)
    if (spec.key == std::string("mu") && spec.plausible && !implausibility("mu", "Pa", *spec.plausible, mu->second).empty())
      return out;  // mu's own warning says it
  const Plausible& band = *strength.shear_wave_speed;
  const double c = std::sqrt(mu->second / rho0);
  if (c >= band.lo && c <= band.hi) return out;
  std::string w = "rho0 = " + short_number(rho0) + " kg/m^3 and mu = " + short_number(mu->second) +
                  " Pa give a shear wave speed sqrt(mu / rho0) = " + short_number(c) + " m/s, " +
                  (c > band.hi ? "above " : "below ") + band.of + " (" + band_text(band, "m/s") + ")";
  // rho0 in g/cm^3 makes it sqrt(1000) times too fast
  const double c_slip = c / std::sqrt(1e3);
  if (c > band.hi && c_slip >= band.lo && c_slip <= band.hi) w += "; is rho0 in g/cm^3?";
  out.push_back(w + " (the deck's units are SI)");
  return out;
}

std::string params_text(const std::vector<ParamSpec>& schema, const ModelParams& p) {
  std::string s;
  for (const auto& spec : schema) {
    if (!p.has(spec.key)) continue;
    s += (s.empty() ? "" : ", ") + std::string(spec.key) + " " +
         (spec.words.empty() ? number_text(p.number(spec.key)) : p.word(spec.key));
  }
  return s;
}

}  // namespace sphlua
