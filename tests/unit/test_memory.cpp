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

// The estimate a deck's bodies are checked against before they are filled
// (bytes_per_particle, api/simulation.hpp) must bound what the engine holds
// after its first steps, in every dimension, for the heaviest usual scene
// (strength, AV, the correction; both integrators; the default and a wide
// smoothing length), and must not be a gross overestimate of it.
TEST_CASE("memory: bytes_per_particle bounds the engine's heap in 1-, 2- and 3-D", "[memory]") {
  if (!SPHLUA_OWN_MALLOC) { WARN("sanitizer allocator: glibc's heap count does not apply"); return; }
  struct Case { int dim; double hdx; IntegratorKind integrator; };
  const Case cases[] = {{1, 1.3, IntegratorKind::Leapfrog}, {1, 1.3, IntegratorKind::PredictorCorrector},
                        {2, 1.3, IntegratorKind::Leapfrog}, {2, 1.3, IntegratorKind::PredictorCorrector},
                        {2, 2.0, IntegratorKind::Leapfrog}, {3, 1.3, IntegratorKind::Leapfrog},
                        {3, 1.3, IntegratorKind::PredictorCorrector}, {3, 2.0, IntegratorKind::Leapfrog}};
  for (const Case& c : cases) {
    const ShapePtr shape = c.dim == 1   ? make_segment(0, 20.0)
                           : c.dim == 2 ? make_rectangle({0, 0, 0}, {150e-3, 150e-3, 0})
                                        : make_box({0, 0, 0}, {30e-3, 30e-3, 30e-3});
    SceneSpec s = hydro_block(c.dim, shape, 2);
    s.hdx = c.hdx;
    s.integrator = c.integrator;
    s.materials[0] = sphlua::test::steel();  // strength: S, L, eps_p
    s.correction.kind = CorrectionKind::ShawReid;
    const double n = static_cast<double>(s.bodies[0].x.size());
    const double before = static_cast<double>(heap_in_use());
    auto sim = Simulation::create(std::move(s));
    sim->advance(2);
    const double measured = (static_cast<double>(heap_in_use()) - before) / n;
    const double estimate = bytes_per_particle(c.dim, c.hdx, 0.2);
    INFO(c.dim << "-D, hdx " << c.hdx << (c.integrator == IntegratorKind::Leapfrog ? ", leapfrog" : ", PC") << ", "
               << n << " particles: " << measured << " B per particle measured, " << estimate << " estimated");
    CHECK(measured <= estimate);
    CHECK(measured >= 0.5 * estimate);
  }
}
