// Memory the engine holds per particle (issue 5: at most 1.5 kB per particle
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
  SceneSpec s;
  s.dim = 3;
  s.hdx = 1.3;
  s.max_steps = 1;
  MaterialSpec m = sphlua::test::steel();
  m.strength.kind = StrengthKind::None;
  s.materials.push_back(m);
  BodySpec b;
  b.name = "block";
  b.dx = 1e-3;
  b.x = lattice_fill(*make_box({0, 0, 0}, {40e-3, 40e-3, 20e-3}), 3, b.dx);
  b.v.assign(b.x.size(), Vec3{10.0, 0, 0});
  const double n = static_cast<double>(b.x.size());
  REQUIRE(n > 30000);
  s.bodies.push_back(std::move(b));
  const double before = static_cast<double>(heap_in_use());
  auto sim = Simulation::create(std::move(s));
  const double per_particle = (static_cast<double>(heap_in_use()) - before) / n;
  INFO("heap added per particle: " << per_particle << " B");
  CHECK(per_particle > 170);  // the fields are there
  CHECK(per_particle < 220);  // and the scene's copy is not
}
