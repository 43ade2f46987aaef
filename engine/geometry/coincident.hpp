// Particles of different bodies at the same place: two bodies that overlap
// with the same lattice (two boxes sharing a corner, a body added twice)
// put pairs of particles on top of each other, each pair with twice the
// density of its neighbours, and the first step blows them apart. The scene
// check refuses them, naming both bodies.
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

#include "api/scene.hpp"

namespace sphlua {

struct Coincidence {
  std::size_t body_a = 0, body_b = 0;  // body_a < body_b
  std::size_t count = 0;               // particles of body_b on a particle of body_a
  std::size_t particle_b = 0;          // the first of them (index within body_b)
  Vec3 where{0, 0, 0};
};

// The first pair of bodies (in body order) with particles closer than
// `fraction` x the smaller of their two spacings. Only the region where the
// two bodies' bounding boxes overlap is searched (a thin slab for bodies that
// touch, nothing for bodies apart), with a sort of its particles by cell and
// 3^dim merges: O(n log n) in the particles there, nothing for one body.
std::optional<Coincidence> find_coincident(const std::vector<BodySpec>& bodies, int dim, double fraction = 0.01);

}  // namespace sphlua
