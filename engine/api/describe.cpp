#include "api/describe.hpp"

#include <sstream>

#include "api/option_words.hpp"
#include "models/registry.hpp"

namespace sphlua {

std::string describe_scene(const SceneDescription& d) {
  const SceneSpec& scene = *d.scene;
  const FieldSet& fields = d.fields;
  std::ostringstream o;
  o << "scene: dim " << d.dim << ", " << d.particles << " particles, kernel "
    << word_of(kKernelWords, scene.kernel) << ", hdx " << scene.hdx << ", ";
  if (fields.variable_h) o << "variable h (h^D rho constant per particle), ";
  if (scene.dt > 0) o << "fixed dt " << scene.dt;
  else o << "CFL " << scene.cfl;
  o << ", t_end " << scene.t_end << "\n";
  if (d.dim == 2) o << "2-D: " << (fields.plane_stress ? "plane stress (sigma_zz = 0, thickness tracked)" : "plane strain") << "\n";
  o << "integrator: " << word_of(kIntegratorWords, scene.integrator)
    << (scene.integrator == IntegratorKind::Leapfrog ? " (kick-drift-kick, 1 force evaluation per step)"
                                                     : " (midpoint, 2 force evaluations per step)") << "\n";
  o << "bodies:\n";
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const auto& body = scene.bodies[b];
    o << "  " << body.name << ": " << d.body_particles[b] << " particles, material "
      << scene.materials[body.material].name << ", dx " << body.dx << (body.fixed ? ", fixed" : "") << "\n";
  }
  o << "materials:\n";
  for (const auto& m : scene.materials) {
    const EosModel* eos = find_eos(m.eos.kind);
    const StrengthModel* st = find_strength(m.strength.kind);
    o << "  " << m.name << ": rho0 " << m.rho0 << ", EOS " << eos->title << " ("
      << params_text(eos->params, m.eos.params) << "), strength " << st->title;
    if (m.strength.any()) o << " (" << params_text(st->params, m.strength.params) << ")";
    o << "\n";
  }
  o << "viscosity: ";
  if (scene.viscosity.enabled) {
    o << "Monaghan, alpha " << scene.viscosity.alpha << ", beta " << scene.viscosity.beta << ", eta "
      << scene.viscosity.eta;
    if (fields.av_switch) {
      o << ", switch " << word_of(kAvSwitchWords, scene.viscosity.av_switch);
      if (scene.viscosity.av_switch == AvSwitch::Shock) o << " (shock_xi " << scene.viscosity.shock_xi << ")";
      else if (scene.viscosity.av_switch == AvSwitch::MorrisMonaghan)
        o << " (alpha_min " << scene.viscosity.alpha_min << ", decay " << scene.viscosity.decay << ")";
    }
    o << "\n";
  } else {
    o << "off\n";
  }
  o << "correction: ";
  if (!fields.correction) {
    o << "off\n";
  } else {
    const CorrectionSpec& c = scene.correction;
    o << "shaw-reid, form "
      << word_of(kCorrectionFormWords, c.form)
      << ", lambda " << c.lambda;
    if (c.limiter == CorrectionLimiter::Shock) o << ", limiter shock (shock_xi " << c.shock_xi << ")\n";
    else o << ", limiter none (gives back the AV at shocks too: it moves shocks)\n";
  }
  o << "contact: "
    << word_of(kContactWords, scene.contact)
    << (scene.bodies.size() > 1 ? "" : " (one body: no inter-body pairs)") << "\n";
  for (const auto& pl : scene.planes) {
    o << "plane '" << pl.name << "': "
      << word_of(kPlaneKindWords, pl.kind)
      << (pl.kind == PlaneKind::Wall     ? " (compression-only: pushes, never pulls)"
          : pl.kind == PlaneKind::Bonded ? " (holds tension)"
                                         : " (the body's mirror image is its other half)")
      << ", " << word_of(kPlaneSlipWords, pl.slip);
    if (pl.friction > 0) o << ", friction " << pl.friction;
    o << "\n";
  }
  o << "pipeline (per step, in order):\n";
  for (Stage s : kStages)
    for (const auto& p : d.passes)
      if (p.stage == s) o << "  [" << stage_name(s) << "] " << p.name << ": " << p.terms << "\n";
  o << "particle order: ";
  if (scene.reorder_every > 0)
    o << "Morton curve over cells of h, within each body: at the start and every " << scene.reorder_every
      << " step(s) (reorder_every = " << scene.reorder_every << "; field id keeps the build order)\n";
  else o << "build order (reorder_every = 0)\n";
  o << "fields:";
  for (const auto& f : d.allocated) o << " " << f;
  o << "\n";
  for (const auto& n : d.notes) o << "note: " << n << "\n";
  return o.str();
}

}  // namespace sphlua
