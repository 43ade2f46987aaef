// Memory the engine holds per particle (the target: at most 1.5 kB per particle
// in 3-D, measured by tools/bench as the peak resident set). Here: what
// building an engine adds to the heap, from glibc's own count.
#include <catch2/catch.hpp>
#include <malloc.h>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"
#include "test_support.hpp"

using namespace sphlua;

namespace {

std::size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

// A hydrodynamic steel block (hdx 1.3, 1 mm spacing) moving at 10 m/s.
SceneSpec hydro_block(int dim, const ShapePtr& shape, long max_steps) {
  SceneSpec s;
  s.dim = dim;
  s.hdx = 1.3;
  s.max_steps = max_steps;
  MaterialSpec m = sphlua::test::steel();
  m.strength = {};
  s.materials.push_back(m);
  BodySpec b;
  b.name = "block";
  b.dx = 1e-3;
  b.x = lattice_fill(*shape, dim, b.dx);
  b.v.assign(b.x.size(), Vec3{10.0, 0, 0});
  s.bodies.push_back(std::move(b));
  return s;
}

}  // namespace

#if defined(__SANITIZE_ADDRESS__)
#define SPHLUA_OWN_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SPHLUA_OWN_MALLOC 0
#endif
#endif
#ifndef SPHLUA_OWN_MALLOC
#define SPHLUA_OWN_MALLOC 1
#endif

// The scene's particle positions and velocities (2 x 24 B per particle in
// 3-D) are moved into the engine; once its particle arrays hold them it
// frees them. A hydrodynamic 3-D block with AV (the default): the engine
// adds its fields (x, v, a: 72 B; 11 scalars: 88 B; body, material, fixed:
// 9 B; AV: a_av, de_av, mu_max and the work pass's v_work, 64 B; with the
// 1/32 slack 240 B) and the material's particle index (4 B), and frees the
// scene's 48 B: 196 B per particle (measured); keeping them gives 244.
TEST_CASE("memory: the engine keeps no copy of the scene's particle positions and velocities", "[memory]") {
  if (!SPHLUA_OWN_MALLOC) { WARN("sanitizer allocator: glibc's heap count does not apply"); return; }
  SceneSpec s = hydro_block(3, make_box({0, 0, 0}, {40e-3, 40e-3, 20e-3}), 1);
  const double n = static_cast<double>(s.bodies[0].x.size());
  REQUIRE(n > 30000);
  const double before = static_cast<double>(heap_in_use());
  auto sim = Simulation::create(std::move(s));
  const double per_particle = (static_cast<double>(heap_in_use()) - before) / n;
  INFO("heap added per particle: " << per_particle << " B");
  CHECK(per_particle > 170);  // the fields are there
  CHECK(per_particle < 220);  // and the scene's copy is not
}

// The leapfrog's "store" policy (2-D) keeps per pair slot W and F (16 B) and,
// when the work pass needs the old pair forces, f and f_i - f_j (32 B more).
// A hydrodynamic scene with AV off books its pressure work per particle
// (physics/momentum_pass.hpp) and must not allocate the 32 B: with about
// 14 slots per particle (skin 0.2) that is some 450 B per particle, against
// the 48 B per particle of the AV's own fields (a_av, de_av, mu_max, v_work).
TEST_CASE("memory: a hydrodynamic 2-D scene without AV keeps no pair forces", "[memory]") {
  if (!SPHLUA_OWN_MALLOC) { WARN("sanitizer allocator: glibc's heap count does not apply"); return; }
  auto heap_after_steps = [](bool av, double& n) {
    SceneSpec s = hydro_block(2, make_rectangle({0, 0, 0}, {200e-3, 100e-3, 0}), 2);
    s.viscosity.enabled = av;
    n = static_cast<double>(s.bodies[0].x.size());
    const double before = static_cast<double>(heap_in_use());
    auto sim = Simulation::create(std::move(s));
    sim->advance(2);
    return (static_cast<double>(heap_in_use()) - before) / n;
  };
  double n = 0;
  const double hydro = heap_after_steps(false, n);
  const double with_av = heap_after_steps(true, n);
  INFO(n << " particles; heap per particle after two steps: AV off " << hydro << " B, AV on " << with_av << " B");
  REQUIRE(n > 15000);
  CHECK(with_av - hydro > 300);  // the pair forces, 32 B per slot, with AV only
  CHECK(hydro < 800);
}
