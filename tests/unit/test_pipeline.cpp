// The pipeline is compiled for the scene: an effect that is off registers
// no pass and allocates no field; switched on, it brings both.
#include <catch2/catch.hpp>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"

using namespace sphlua;

namespace {

bool has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

// Two small 2-D blocks, everything off: hydrodynamics only, one continuum.
SceneSpec bare() {
  SceneSpec s;
  s.dim = 2;
  s.max_steps = 1;
  s.viscosity.enabled = false;
  s.correction.kind = CorrectionKind::Off;
  s.contact = ContactMode::Continuum;
  MaterialSpec m;
  m.name = "m";
  m.rho0 = 1000.0;
  m.eos = EosSpec::of("linear", {{"K", 1e9}});
  s.materials.push_back(m);
  for (int k = 0; k < 2; ++k) {
    BodySpec b;
    b.name = k ? "b" : "a";
    b.dx = 1e-3;
    b.x = lattice_fill(*make_rectangle(Vec3{k * 6e-3, 0, 0}, Vec3{k * 6e-3 + 5e-3, 5e-3, 0}), 2, 1e-3);
    b.v.assign(b.x.size(), Vec3{0, 0, 0});
    s.bodies.push_back(b);
  }
  return s;
}

struct EffectCase {
  const char* name;
  std::function<void(SceneSpec&)> on;
  std::vector<std::string> passes, fields;
};

}  // namespace

TEST_CASE("pipeline: a disabled effect has no pass and no field", "[pipeline]") {
  auto elastic = [](SceneSpec& s) { s.materials[0].strength = StrengthSpec::of("elastic", {{"mu", 1e9}}); };
  auto wall = [](double friction) {  // a wall below the blocks
    PlaneSpec p;
    p.name = "wall";
    p.normal = {0, 1, 0};
    p.point = {0, -1e-3, 0};
    p.friction = friction;
    return p;
  };
  const std::vector<EffectCase> effects = {
      {"strength", elastic, {"strength[m]"}, {"S", "L", "eps_p"}},
      {"viscosity", [](SceneSpec& s) { s.viscosity.enabled = true; }, {}, {"a_av", "de_av", "mu_max", "alpha_av"}},
      {"correction",
       [](SceneSpec& s) { s.viscosity.enabled = true; s.correction.kind = CorrectionKind::ShawReid; },
       {"correction"}, {"a_av_smooth", "de_av_smooth"}},
      {"artificial stress",
       [&](SceneSpec& s) { elastic(s); s.artificial_stress.enabled = true; }, {"artificial_stress"}, {"R"}},
      {"xsph", [](SceneSpec& s) { s.xsph.enabled = true; }, {"xsph"}, {"v_xsph"}},
      {"av switch",
       [](SceneSpec& s) { s.viscosity.enabled = true; s.viscosity.av_switch = AvSwitch::MorrisMonaghan; },
       {"av_switch"}, {}},
      {"plane", [&](SceneSpec& s) { s.planes = {wall(0.0)}; },
       {"mirror_ghosts", "mirror_sync_velocity", "mirror_sync_state"}, {}},
      {"wall friction", [&](SceneSpec& s) { s.planes = {wall(0.3)}; },
       {"mirror_ghosts", "wall_friction"}, {"friction_power"}},
      {"gradient correction", [&](SceneSpec& s) { elastic(s); s.gradient_correction = true; }, {"gradient_correction"}, {}},
      {"plane stress", [&](SceneSpec& s) { elastic(s); s.planar = Planar::Stress; }, {"strength[m]"}, {"thickness"}},
  };
  const auto base = Simulation::create(bare());
  const std::vector<std::string> base_passes = base->passes(), base_fields = base->fields();
  for (const auto& e : effects) {
    INFO(e.name);
    SceneSpec s = bare();
    e.on(s);
    const auto sim = Simulation::create(s);
    for (const auto& p : e.passes) {
      CHECK(has(sim->passes(), p));
      CHECK_FALSE(has(base_passes, p));
    }
    for (const auto& f : e.fields) {
      CHECK(has(sim->fields(), f));
      CHECK_FALSE(has(base_fields, f));
    }
  }
  // the options of an effect that is on stay out when not asked for: a
  // frictionless plane has no friction, strength alone no gradient
  // correction and no thickness (plane strain)
  {
    SceneSpec s = bare();
    elastic(s);
    s.planes = {PlaneSpec{"wall", {0, -1e-3, 0}, {0, 1, 0}, PlaneKind::Wall}};
    const auto sim = Simulation::create(s);
    CHECK_FALSE(has(sim->passes(), "wall_friction"));
    CHECK_FALSE(has(sim->passes(), "gradient_correction"));
    CHECK_FALSE(has(sim->fields(), "friction_power"));
    CHECK_FALSE(has(sim->fields(), "thickness"));
  }
  // hydrodynamics only: the bare minimum of passes
  CHECK(base_passes == std::vector<std::string>{"work_old", "neighbour_search", "continuity", "eos[m]", "momentum"});
  // and a term that is off is absent from the pair passes' own description
  CHECK(base->describe().find("AV") == std::string::npos);
  CHECK(base->describe().find("deviatoric") == std::string::npos);
}
