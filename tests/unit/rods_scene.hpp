// The elastic-rods impact of docs/validation.md P1 as a SceneSpec, for engine
// tests that do not go through Lua.
#pragma once
#include <cmath>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"

namespace sphlua::test {

struct RodsOptions {
  int n = 200;            // particles per rod
  double L = 0.1, v0 = 10.0, rho0 = 2700.0, E = 70e9;
  bool av = true;
  double alpha = 1.0, beta = 1.0;
  bool correction = false;
  double t_end_over_tc = 1.5;  // in units of the contact time 2L/c0
  ContactMode contact = ContactMode::CompressionOnly;
};

inline double rods_c0(const RodsOptions& o) { return std::sqrt(o.E / o.rho0); }

inline SceneSpec rods_scene(const RodsOptions& o) {
  SceneSpec s;
  s.dim = 1;
  s.hdx = 1.3;
  s.cfl = 0.3;
  s.t_end = o.t_end_over_tc * 2.0 * o.L / rods_c0(o);
  s.viscosity.enabled = o.av;
  s.viscosity.alpha = o.alpha;
  s.viscosity.beta = o.beta;
  s.correction.kind = o.correction ? CorrectionKind::ShawReid : CorrectionKind::Off;
  s.contact = o.contact;
  MaterialSpec m;
  m.name = "aluminium";
  m.rho0 = o.rho0;
  m.eos = EosSpec::of("linear", {{"K", o.E}});
  s.materials.push_back(m);
  const double dx = o.L / o.n;
  for (int side = 0; side < 2; ++side) {
    BodySpec b;
    b.name = side == 0 ? "left" : "right";
    b.dx = dx;
    b.x = side == 0 ? lattice_fill(*make_segment(-o.L, 0.0), 1, dx) : lattice_fill(*make_segment(0.0, o.L), 1, dx);
    b.v.assign(b.x.size(), Vec3{side == 0 ? o.v0 : -o.v0, 0, 0});
    s.bodies.push_back(b);
  }
  return s;
}

}  // namespace sphlua::test
