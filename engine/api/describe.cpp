#include "api/describe.hpp"

#include <sstream>

#include "materials/model_names.hpp"

namespace sphlua {

std::string describe_scene(const SceneDescription& d) {
  const SceneSpec& scene = *d.scene;
  const FieldSet& fields = d.fields;
  std::ostringstream o;
  o << "scene: dim " << d.dim << ", " << d.particles << " particles, kernel "
    << (scene.kernel == KernelKind::WendlandC2 ? "Wendland C2" : "cubic spline") << ", hdx " << scene.hdx << ", ";
  if (scene.dt > 0) o << "fixed dt " << scene.dt;
  else o << "CFL " << scene.cfl;
  o << ", t_end " << scene.t_end << "\n";
  if (d.dim == 2) o << "2-D: " << (fields.plane_stress ? "plane stress (sigma_zz = 0, thickness tracked)" : "plane strain") << "\n";
  o << "integrator: " << (scene.integrator == IntegratorKind::Leapfrog
                              ? "leapfrog (kick-drift-kick, 1 force evaluation per step)"
                              : "predictor-corrector (midpoint, 2 force evaluations per step)") << "\n";
  o << "bodies:\n";
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const auto& body = scene.bodies[b];
    o << "  " << body.name << ": " << d.body_particles[b] << " particles, material "
      << scene.materials[body.material].name << ", dx " << body.dx << (body.fixed ? ", fixed" : "") << "\n";
  }
  o << "materials:\n";
  for (const auto& m : scene.materials) {
    o << "  " << m.name << ": rho0 " << m.rho0 << ", EOS " << eos_name(m.eos.kind);
    if (m.eos.kind == EosKind::Linear) o << " (K " << m.eos.K << ")";
    else if (m.eos.kind == EosKind::Tait) o << " (c0 " << m.eos.c0 << ", gamma " << m.eos.gamma << ")";
    else if (m.eos.kind == EosKind::IdealGas) o << " (gamma " << m.eos.gamma << ")";
    else o << " (C " << m.eos.C << ", S " << m.eos.S << ", Gamma " << m.eos.Gamma << ", tension "
           << (m.eos.tension == MgTension::Linear ? "linear" : "cubic") << ")";
    o << ", strength " << strength_name(m.strength.kind);
    if (m.strength.kind != StrengthKind::None) o << " (mu " << m.strength.mu;
    if (m.strength.kind == StrengthKind::VonMises) o << ", yield " << m.strength.yield;
    if (m.strength.kind == StrengthKind::VonMises && m.strength.hardening > 0) o << ", hardening " << m.strength.hardening;
    if (m.strength.kind == StrengthKind::JohnsonCook)
      o << ", A " << m.strength.jc.A << ", B " << m.strength.jc.B << ", n " << m.strength.jc.n << ", C " << m.strength.jc.C;
    if (m.strength.kind != StrengthKind::None) o << ")";
    o << "\n";
  }
  o << "viscosity: ";
  if (scene.viscosity.enabled) {
    o << "Monaghan, alpha " << scene.viscosity.alpha << ", beta " << scene.viscosity.beta << ", eta "
      << scene.viscosity.eta;
    if (fields.av_switch && scene.viscosity.av_switch == AvSwitch::Balsara) o << ", Balsara switch";
    else if (fields.av_switch)
      o << ", Morris-Monaghan switch (alpha_min " << scene.viscosity.alpha_min << ", decay " << scene.viscosity.decay << ")";
    o << "\n";
  } else {
    o << "off\n";
  }
  o << "correction: ";
  if (!fields.correction) o << "off\n";
  else o << "shaw-reid, form "
         << (scene.correction.form == CorrectionForm::Paper ? "paper" : scene.correction.form == CorrectionForm::Shepard ? "shepard" : "conservative")
         << ", lambda " << scene.correction.lambda << "\n";
  o << "contact: "
    << (scene.contact == ContactMode::CompressionOnly ? "compression-only" : "continuum")
    << (scene.bodies.size() > 1 ? "" : " (one body: no inter-body pairs)") << "\n";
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
