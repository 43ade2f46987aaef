// The engine's API alone, no Lua: a scene as plain data (materials, bodies
// filled from shapes), a step callback, the run, and the final state. Two
// elastic aluminium rods meet at 10 m/s (the rods deck's problem, 1-D).
#include <sphlua/api/simulation.hpp>
#include <sphlua/geometry/shape.hpp>

#include <cmath>
#include <cstdio>

int main() {
  sphlua::SceneSpec scene;
  scene.dim = 1;
  const double L = 0.1, v0 = 10, rho0 = 2700, E = 70e9, c0 = std::sqrt(E / rho0);
  scene.t_end = 3 * L / c0;  // contact lasts 2L/c0

  sphlua::MaterialSpec al;
  al.name = "aluminium";
  al.rho0 = rho0;
  al.eos = sphlua::EosSpec::of("linear", {{"K", E}});  // sphlua --list-models: the models and their parameters
  scene.materials.push_back(al);

  const double dx = L / 100;
  for (const double side : {-1.0, 1.0}) {
    sphlua::BodySpec rod;
    rod.name = side < 0 ? "left" : "right";
    rod.material = 0;
    rod.dx = dx;
    rod.x = sphlua::lattice_fill(*sphlua::make_segment(side < 0 ? -L : 0.0, side < 0 ? 0.0 : L), 1, dx);
    rod.v.assign(rod.x.size(), sphlua::Vec3{-side * v0, 0, 0});
    scene.bodies.push_back(rod);
  }

  auto sim = sphlua::Simulation::create(scene);  // sphlua::SceneError names a bad option
  sim->add_hook(1, [](sphlua::StepView& s) { s.record("ke", s.kinetic_energy()); });
  const sphlua::RunStats stats = sim->run();

  const auto& ke = sim->series().at("ke").value;
  const double mass = rho0 * L;
  const double v_left = sim->state().momentum(sim->state().body_index("left"))[0] / mass;
  std::printf("%ld steps, %ld particles: ke_recovery %.4f, left rod at %.3f m/s (exact: %.1f)\n", stats.steps,
              stats.particles, ke.back() / ke.front(), v_left, -v0);
  return std::abs(v_left + v0) < 0.1 * v0 ? 0 : 1;
}
