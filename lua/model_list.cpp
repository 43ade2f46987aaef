// Markdown from the engine's registry (models/registry.hpp), so that
// docs/models.md is this output under a heading (tools/reference_docs
// writes it and checks it).
#include "model_list.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "models/registry.hpp"

namespace sphlua::lua {

namespace {

std::string default_text(const ParamSpec& p) {
  if (!p.words.empty()) return std::string("`") + p.words.front() + "`";
  if (!p.fallback) return "required";
  char b[32];
  std::snprintf(b, sizeof b, "%g", *p.fallback);
  return b;
}

void table(std::ostream& out, const std::vector<ParamSpec>& params) {
  if (params.empty()) {
    out << "No parameters.\n\n";
    return;
  }
  out << "| parameter | units | range | default | plausible (warned outside) | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& p : params)
    out << "| `" << p.key << "` | " << p.units << " | " << range_text(p) << " | " << default_text(p) << " | "
        << (p.plausible ? band_text(*p.plausible, p.units) : std::string("-")) << " | " << p.meaning << " |\n";
  out << "\n";
}

}  // namespace

void print_model_list(std::ostream& out) {
  out << "## Equations of state: `sph.material{ eos = { kind = ..., ... } }`\n\n";
  for (const auto& m : eos_models()) {
    out << "### `" << m.kind << "` (" << m.title << ")\n\n" << m.summary
        << (m.takes_strength ? "" : "; a material with it has no strength") << ".\n\n";
    table(out, m.params);
  }
  out << "## Strength models: `sph.material{ strength = { kind = ..., ... } }`\n\n";
  for (const auto& m : strength_models()) {
    out << "### `" << m.kind << "` (" << m.title << ")\n\n" << m.summary << ".";
    if (m.density && m.shear_wave_speed)
      out << " A material with it is a solid: warned when `rho0` is outside " << band_text(*m.density, "kg/m^3")
          << " or its shear wave speed sqrt(mu / rho0) outside " << band_text(*m.shear_wave_speed, "m/s") << ".";
    out << "\n\n";
    table(out, m.params);
  }
  out << "## Optional passes: `sph.simulation{ <name> = { ... } }`\n\n";
  if (pass_models().empty()) out << "None registered.\n\n";
  for (const auto& m : pass_models()) {
    out << "### `" << m.name << "`\n\n" << m.summary << ".\n\n";
    table(out, m.params);
  }
}

}  // namespace sphlua::lua
