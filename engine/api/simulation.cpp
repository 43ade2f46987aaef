// Simulation::create: checks the scene as a whole (each check names the deck
// option at fault) and picks the engine for the scene's dimension.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "api/engine.hpp"
#include "models/registry.hpp"
#include "geometry/coincident.hpp"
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

// The models by name (models/registry.hpp) and their parameters against
// their declarations: the one check of a model's ranges (the Lua layer runs
// it when the deck declares the material, to name the deck line).
void validate_material(MaterialSpec& m) {
  const std::string who = "material '" + m.name + "': ";
  require(std::isfinite(m.rho0) && m.rho0 > 0, "rho0", who + "rho0 must be > 0");
  const EosModel* eos = find_eos(m.eos.kind);
  require(eos != nullptr, "eos.kind", who + "unknown EOS kind '" + m.eos.kind + "' (known: " + eos_kinds() + ")");
  const StrengthModel* st = find_strength(m.strength.kind);
  require(st != nullptr, "strength.kind",
          who + "unknown strength kind '" + m.strength.kind + "' (known: " + strength_kinds() + ")");
  try {
    check_params(eos->params, m.eos.params, "material '" + m.name + "', " + eos->title + " EOS");
  } catch (const ParamError& e) {
    throw SceneError("eos." + e.key, e.what());
  }
  try {
    check_params(st->params, m.strength.params, "material '" + m.name + "', " + st->title + " strength");
  } catch (const ParamError& e) {
    throw SceneError("strength." + e.key, e.what());
  }
  if (st->check) {
    std::string key;
    const std::string why = st->check(m.strength.params, &key);
    require(why.empty(), "strength." + key, who + st->title + " strength: " + why);
  }
  require(eos->takes_strength || !m.strength.any(), "strength",
          who + "a material with the " + eos->title + " EOS has no strength");
  // Parameters each in range can still give no usable sound speed (C^2 or
  // K / rho0 overflowing): the time step and the AV would be inf or NaN.
  const std::string eos_option = "eos." + std::string(eos->params.empty() ? "kind" : eos->params.front().key);
  const double c2 = eos->value(m.eos.params, m.rho0, m.rho0, 0.0).dpdrho;
  char c2_text[64];
  std::snprintf(c2_text, sizeof c2_text, std::isfinite(c2) ? "c^2 = %g" : "c^2 is not a finite number", c2);
  require(std::isfinite(c2) && c2 > 0, eos_option,
          who + "the EOS gives no finite, positive sound speed at rho0 (" + c2_text + ")");
  if (m.strength.any())
    require(std::isfinite(c2 + 4.0 / 3.0 * m.strength.params.number("mu") / m.rho0), "strength.mu",
            who + "the shear modulus gives no finite sound speed at rho0");
}

void validate(SceneSpec& s) {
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
  if (s.correction.limiter == CorrectionLimiter::Shock)
    require(std::isfinite(s.correction.shock_xi) && s.correction.shock_xi > 0, "correction.shock_xi",
            "the correction's shock limiter needs shock_xi > 0");
  for (const auto& pl : s.planes) {
    double n2 = 0;
    for (int d = 0; d < 3; ++d) n2 += pl.normal[d] * pl.normal[d];
    require(std::isfinite(n2) && n2 > 0, "normal", "plane '" + pl.name + "': the normal must be a non-zero vector");
    for (int d = s.dim; d < 3; ++d)
      require(pl.normal[d] == 0, "normal", "plane '" + pl.name + "': the normal has a component beyond dim");
  }
  require(!s.materials.empty(), "material", "the scene has no material");
  for (auto& m : s.materials) validate_material(m);
  require(!s.bodies.empty(), "body", "the scene has no body");
  for (const auto& b : s.bodies) {
    const std::string who = "body '" + b.name + "': ";
    require(b.material >= 0 && static_cast<std::size_t>(b.material) < s.materials.size(), "material",
            who + "unknown material");
    require(std::isfinite(b.dx) && b.dx > 0, "dx", who + "dx must be > 0");
    require(!b.x.empty(), "shape", who + "the shape holds no particle at this dx");
    require(b.v.size() == b.x.size(), "velocity", who + "one velocity per particle");
    // A speed whose square overflows leaves the time step no finite limit
    // (dt = h / |v| = 0): refused here, naming the body, not diagnosed at
    // step 0 as a time step that nothing limits.
    for (std::size_t i = 0; i < b.v.size(); ++i) {
      double v2 = 0;
      for (int d = 0; d < 3; ++d) v2 += b.v[i][d] * b.v[i][d];
      if (!std::isfinite(v2)) {
        char text[160];
        std::snprintf(text, sizeof text, "(%g, %g, %g)", b.v[i][0], b.v[i][1], b.v[i][2]);
        require(false, "velocity",
                who + "the initial velocity of particle " + std::to_string(i) + ", " + text +
                    " m/s, is not physical: its square is not a finite number (speeds must stay far below 1e154 m/s)");
      }
    }
    require(std::isfinite(b.site_volume) && b.site_volume >= 0, "lattice", who + "the site volume must be >= 0 (0: dx^dim)");
    require(std::isfinite(b.h_spacing) && b.h_spacing >= 0, "lattice", who + "the h spacing must be >= 0 (0: dx)");
    require(b.rho.empty() || b.rho.size() == b.x.size(), "rho", who + "one initial density per particle (or none)");
    require(b.e.empty() || b.e.size() == b.x.size(), "e", who + "one initial internal energy per particle (or none)");
    for (double r : b.rho) require(std::isfinite(r) && r > 0, "rho", who + "the initial density must be > 0");
    for (double e : b.e) require(std::isfinite(e) && e >= 0, "e", who + "the initial internal energy must be >= 0");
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
      const std::string fix =
          b.rotated_lattice
              ? "A rotated or close-packed lattice puts sites at any distance from a face: start the shape a quarter "
                "spacing (or more) off the plane"
              : "Lattice sites are origin + (k + 1/2) dx: for a face on the plane leave origin unset (the shape's "
                "lower bound), or move it by half a spacing";
      require(close == 0, "origin",
              who + std::to_string(close) + " particle(s) start within a quarter spacing of plane '" + pl.name +
                  "' or behind it (" + where + "): a particle on a mirror plane coincides with its own ghost image. " +
                  fix);
    }
    if (s.guards.domain_given)
      for (std::size_t i = 0; i < b.x.size(); ++i)
        for (int d = 0; d < s.dim; ++d)
          require(b.x[i][d] >= s.guards.domain_min[d] && b.x[i][d] <= s.guards.domain_max[d], "domain",
                  who + "particle " + std::to_string(i) + " starts outside the domain (component " + std::to_string(d + 1) +
                      " = " + std::to_string(b.x[i][d]) + ")");
  }
  for (auto& pass : s.passes) {
    const PassModel* m = find_pass(pass.name);
    require(m != nullptr, pass.name, "no optional pass is registered as '" + pass.name + "'");
    try {
      check_params(m->params, pass.params, "pass '" + pass.name + "'");
    } catch (const ParamError& e) {
      throw SceneError(pass.name + "." + e.key, e.what());
    }
    if (m->check) {
      const std::string why = m->check(pass.params, s);
      require(why.empty(), pass.name, "pass '" + pass.name + "': " + why);
    }
  }
  if (const auto c = find_coincident(s.bodies, s.dim)) {
    const auto& a = s.bodies[c->body_a];
    const auto& b = s.bodies[c->body_b];
    char at[128];
    int len = std::snprintf(at, sizeof at, "(%g", c->where[0]);
    for (int d = 1; d < s.dim && len > 0 && len < static_cast<int>(sizeof at); ++d)
      len += std::snprintf(at + len, sizeof at - static_cast<std::size_t>(len), ", %g", c->where[d]);
    if (len > 0 && len < static_cast<int>(sizeof at)) std::snprintf(at + len, sizeof at - static_cast<std::size_t>(len), ")");
    require(false, "shape",
            "body '" + b.name + "': " + std::to_string(c->count) + " particle(s) coincide with particles of body '" + a.name +
                "', closer than 1 % of the smaller spacing (the first: particle " + std::to_string(c->particle_b) +
                " at x = " + at +
                "): the two bodies overlap. Move one of them, or make them one body (sph.union) if they are one piece");
  }
  require(std::isfinite(s.guards.max_speed) && s.guards.max_speed >= 0, "max_speed", "max_speed must be > 0");
  require(s.guards.max_projected_steps > 0, "max_projected_steps", "max_projected_steps must be > 0");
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
