// Simulation::create: checks the scene as a whole (each check names the deck
// option at fault) and picks the engine for the scene's dimension.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "api/engine.hpp"
#include "materials/eos.hpp"
#include "pipeline/compiled_effects.hpp"

namespace sphlua {

// A build with effects compiled out says so (pipeline/compiled_effects.hpp).
const char* version() {
  static const std::string v = [] {
    std::string s = SPHLUA_VERSION, out;
    for (Effect e : {Effect::Strength, Effect::Viscosity, Effect::Correction, Effect::ArtificialStress, Effect::Xsph,
                     Effect::Contact, Effect::Friction})
      if (!effect_compiled(e)) {
        if (!out.empty()) out.append(", ");
        out.append(effect_cmake_name(e));
      }
    if (!out.empty()) s.append(" (built without ").append(out).append(")");
    return s;
  }();
  return v.c_str();
}

namespace {

void require(bool ok, const std::string& option, const std::string& what) {
  if (!ok) throw SceneError(option, what);
}

void validate_material(const MaterialSpec& m) {
  const std::string who = "material '" + m.name + "': ";
  require(std::isfinite(m.rho0) && m.rho0 > 0, "rho0", who + "rho0 must be > 0");
  if (m.eos.kind == EosKind::Linear) {
    require(std::isfinite(m.eos.K) && m.eos.K > 0, "eos.K", who + "the linear EOS needs K > 0");
  } else if (m.eos.kind == EosKind::Tait) {
    require(std::isfinite(m.eos.c0) && m.eos.c0 > 0, "eos.c0", who + "Tait needs c0 > 0");
    require(std::isfinite(m.eos.gamma) && m.eos.gamma >= 1, "eos.gamma", who + "Tait needs gamma >= 1");
  } else if (m.eos.kind == EosKind::IdealGas) {
    require(std::isfinite(m.eos.gamma) && m.eos.gamma > 1, "eos.gamma", who + "an ideal gas needs gamma > 1");
    require(m.strength.kind == StrengthKind::None, "strength", who + "an ideal gas has no strength");
  } else {
    require(std::isfinite(m.eos.C) && m.eos.C > 0, "eos.C", who + "Mie-Grueneisen needs C > 0");
    require(std::isfinite(m.eos.S) && m.eos.S >= 0, "eos.S", who + "Mie-Grueneisen needs S >= 0");
    require(std::isfinite(m.eos.Gamma) && m.eos.Gamma >= 0, "eos.Gamma", who + "Mie-Grueneisen needs Gamma >= 0");
  }
  if (m.strength.kind != StrengthKind::None)
    require(std::isfinite(m.strength.mu) && m.strength.mu > 0, "strength.mu", who + "strength needs mu > 0");
  if (m.strength.kind == StrengthKind::VonMises) {
    require(std::isfinite(m.strength.yield) && m.strength.yield > 0, "strength.yield",
            who + "von Mises needs yield > 0");
    require(std::isfinite(m.strength.hardening) && m.strength.hardening >= 0, "strength.hardening",
            who + "the hardening modulus must be >= 0");
  }
  // Parameters each in range can still give no usable sound speed (C^2 or
  // K / rho0 overflowing): the time step and the AV would be inf or NaN.
  const char* eos_option = m.eos.kind == EosKind::Linear         ? "eos.K"
                           : m.eos.kind == EosKind::MieGruneisen ? "eos.C"
                           : m.eos.kind == EosKind::Tait         ? "eos.c0"
                                                                 : "eos.gamma";
  const double c2 = std::visit([&](const auto& eos) { return double(eos(m.rho0, 0.0).dpdrho); }, make_eos(m));
  char c2_text[64];
  std::snprintf(c2_text, sizeof c2_text, std::isfinite(c2) ? "c^2 = %g" : "c^2 is not a finite number", c2);
  require(std::isfinite(c2) && c2 > 0, eos_option,
          who + "the EOS gives no finite, positive sound speed at rho0 (" + c2_text + ")");
  if (m.strength.kind != StrengthKind::None)
    require(std::isfinite(c2 + 4.0 / 3.0 * m.strength.mu / m.rho0), "strength.mu",
            who + "the shear modulus gives no finite sound speed at rho0");
  if (m.strength.kind == StrengthKind::JohnsonCook) {
    const auto& j = m.strength.jc;
    require(std::isfinite(j.A + j.B + j.n + j.C + j.epsdot0), "strength.A",
            who + "Johnson-Cook parameters must be finite");
    require(j.A > 0, "strength.A", who + "Johnson-Cook needs A > 0");
    require(j.B >= 0 && j.n > 0, "strength.B", who + "Johnson-Cook needs B >= 0 and n > 0");
    require(j.C >= 0 && j.epsdot0 > 0, "strength.C", who + "Johnson-Cook needs C >= 0 and epsdot0 > 0");
    require(j.cv >= 0 && (j.cv == 0 || (j.T_melt > j.T_room && j.m > 0)), "strength.T_melt",
            who + "Johnson-Cook thermal softening needs cv > 0, T_melt > T_room and m > 0 (or cv = 0: none)");
  }
}

void validate(const SceneSpec& s) {
  require(s.dim >= 1 && s.dim <= 3, "dim", "dim must be 1, 2 or 3");
  require(std::isfinite(s.hdx) && s.hdx > 0, "hdx", "hdx must be > 0");
  require(std::isfinite(s.cfl) && s.cfl > 0 && s.cfl <= 1, "cfl", "cfl must be in (0, 1]");
  require(std::isfinite(s.neighbour_skin) && s.neighbour_skin >= 0 && s.neighbour_skin <= 1, "neighbour_skin",
          "neighbour_skin must be in [0, 1] (a fraction of the kernel support)");
  require(std::isfinite(s.dt) && s.dt >= 0, "dt", "dt must be >= 0 (0: CFL time step)");
  require(s.t_end > 0 || s.max_steps > 0, "t_end", "give t_end > 0 or max_steps > 0");
  require(s.max_steps >= 0, "max_steps", "max_steps must be >= 0");
  if (s.viscosity.enabled) {
    require(s.viscosity.alpha >= 0, "viscosity.alpha", "alpha must be >= 0");
    require(s.viscosity.beta >= 0, "viscosity.beta", "beta must be >= 0");
    require(s.viscosity.eta > 0, "viscosity.eta", "eta must be > 0");
    if (s.viscosity.av_switch == AvSwitch::MorrisMonaghan) {
      require(s.viscosity.alpha_min >= 0 && s.viscosity.alpha_min <= s.viscosity.alpha, "viscosity.alpha_min",
              "the switch needs 0 <= alpha_min <= alpha (alpha is its maximum)");
      require(s.viscosity.decay > 0, "viscosity.decay", "the switch's decay must be > 0");
    }
    if (s.viscosity.av_switch == AvSwitch::Shock)
      require(std::isfinite(s.viscosity.shock_xi) && s.viscosity.shock_xi > 0, "viscosity.shock_xi",
              "the shock switch's shock_xi must be > 0");
  }
  require(std::isfinite(s.correction.lambda) && s.correction.lambda >= 0, "correction.lambda",
          "lambda must be >= 0");
  for (const auto& pl : s.planes) {
    double n2 = 0;
    for (int d = 0; d < 3; ++d) n2 += pl.normal[d] * pl.normal[d];
    require(std::isfinite(n2) && n2 > 0, "normal", "plane '" + pl.name + "': the normal must be a non-zero vector");
    for (int d = s.dim; d < 3; ++d)
      require(pl.normal[d] == 0, "normal", "plane '" + pl.name + "': the normal has a component beyond dim");
  }
  require(!s.materials.empty(), "material", "the scene has no material");
  for (const auto& m : s.materials) validate_material(m);
  require(!s.bodies.empty(), "body", "the scene has no body");
  for (const auto& b : s.bodies) {
    const std::string who = "body '" + b.name + "': ";
    require(b.material >= 0 && static_cast<std::size_t>(b.material) < s.materials.size(), "material",
            who + "unknown material");
    require(std::isfinite(b.dx) && b.dx > 0, "dx", who + "dx must be > 0");
    require(!b.x.empty(), "shape", who + "the shape holds no particle at this dx");
    require(b.v.size() == b.x.size(), "velocity", who + "one velocity per particle");
    // A particle on (or behind) a mirror plane coincides with its own ghost
    // image: W(0) in its density from the first step, and a wall row that
    // the plane holds within microns of itself (measured: the effects bench
    // deck had its first row on the wall; with XSPH and artificial stress it
    // blew up at the wall corner after 1.3 us). The usual cause is a lattice
    // with a site on the plane: sites are origin + (k + 1/2) dx.
    for (const auto& pl : s.planes) {
      double n2 = 0;
      for (int d = 0; d < 3; ++d) n2 += pl.normal[d] * pl.normal[d];
      const double inv = 1.0 / std::sqrt(n2);
      std::size_t close = 0;
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& x : b.x) {
        double dist = 0;
        for (int d = 0; d < 3; ++d) dist += (x[d] - pl.point[d]) * pl.normal[d] * inv;
        if (dist < 0.25 * b.dx) ++close;
        nearest = std::min(nearest, dist);
      }
      char where[96];
      std::snprintf(where, sizeof where, "the nearest %s %.3g m", nearest < 0 ? "behind it by" : "at", std::abs(nearest));
      require(close == 0, "origin",
              who + std::to_string(close) + " particle(s) start within a quarter spacing of plane '" + pl.name +
                  "' or behind it (" + where +
                  "): a particle on a mirror plane coincides with its own ghost image. Lattice sites are origin + "
                  "(k + 1/2) dx: for a face on the plane leave origin unset (the shape's lower bound), or move it by "
                  "half a spacing");
    }
    if (s.guards.domain_given)
      for (std::size_t i = 0; i < b.x.size(); ++i)
        for (int d = 0; d < s.dim; ++d)
          require(b.x[i][d] >= s.guards.domain_min[d] && b.x[i][d] <= s.guards.domain_max[d], "domain",
                  who + "particle " + std::to_string(i) + " starts outside the domain (component " + std::to_string(d + 1) +
                      " = " + std::to_string(b.x[i][d]) + ")");
  }
  require(std::isfinite(s.guards.max_speed) && s.guards.max_speed >= 0, "max_speed", "max_speed must be > 0");
  require(s.guards.dt_collapse > 0 && s.guards.dt_collapse < 1, "dt_collapse", "dt_collapse must be in (0, 1)");
}

}  // namespace

std::unique_ptr<Simulation> Simulation::create(SceneSpec scene) {
  validate(scene);
  switch (scene.dim) {
    case 1: return std::make_unique<Engine<1>>(std::move(scene));
    case 2: return std::make_unique<Engine<2>>(std::move(scene));
    default: return std::make_unique<Engine<3>>(std::move(scene));
  }
}

}  // namespace sphlua
