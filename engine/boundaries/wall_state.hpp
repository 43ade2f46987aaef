// What the rigid planes keep between force evaluations (docs/contact.md),
// per plane and body: the force the plane exerts on the body (summed by the
// momentum pass over the pairs with the plane's mirror ghosts: the far rows),
// the AV heating of those pairs, and, for a compression-only wall, whether
// it is in contact with the body and which of its ghost pairs it has cut
// (boundaries/wall_contact.hpp). Engine-owned, checkpointed; indexed
// [plane * bodies + body].
#pragma once
#include <array>
#include <map>
#include <vector>

#include "core/types.hpp"

namespace sphlua {

// A ghost pair of a compression-only wall that its contact has cut, keyed by
// its two owned particles (the one paired and the ghost's source, smaller
// index first: the pair and its mirror image are one decision) and the
// plane, with its squared distance when cut (it rejoins only once back as
// close, as pairs between bodies do: physics/continuity_pass.hpp).
using WallCutPairs = std::map<std::array<int, 3>, Real>;

template <int D>
struct WallState {
  using Vec = typename Dim<D>::Vec;
  int planes = 0, bodies = 0;
  std::vector<Vec> force;              // force on the body from the plane, last momentum pass
  std::vector<Real> av_power;          // AV heat rate of the body's pairs with the plane's ghosts [W]
  std::vector<unsigned char> closed;   // compression-only wall: in contact with the body
  WallCutPairs cut;
  // Which plane each ghost mirrors (MirrorGhosts::source_planes(), by ghost
  // index - owned) and which owned particle: set by the engine, rebuilt
  // with the ghosts.
  const std::vector<int>* ghost_plane = nullptr;
  const std::vector<int>* ghost_source = nullptr;

  void resize(int np, int nb) {
    planes = np;
    bodies = nb;
    force.assign(static_cast<std::size_t>(np * nb), Vec::Zero());
    av_power.assign(static_cast<std::size_t>(np * nb), 0.0);
    closed.assign(static_cast<std::size_t>(np * nb), 0);
  }
};

}  // namespace sphlua
