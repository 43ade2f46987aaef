// Per pair slot, what one pair pass leaves for the later ones that visit the
// same pairs at the same positions (the "store" policy). Per step the
// leapfrog visits each pair four times: continuity, momentum, and on the next
// step (before the drift) the work of the old forces and XSPH. With "store",
//  - the neighbour pass's pair filter evaluates W and F = (dW/dr)/r per slot
//    (where it has x_ij, r^2 and h_j in hand), so the continuity and momentum
//    passes, the next work pass and XSPH skip the square root and the kernel
//    (positions do not move between them; x_ij is recomputed, the same
//    subtraction, so the pair is bitwise the one the kernel path gives);
//  - the momentum pass keeps its force f and the split fi - fj per slot, so
//    the work pass only takes dot products with the new velocity.
// That costs 16 + 16 D bytes per slot (48 B in 2-D, some 0.8 kB per particle
// on the rings): cheap in 1-D and 2-D, where the recompute made the rings
// 2.3x slower; in 3-D (about 2.5x the slots, and memory-bound) the
// "recompute" policy stays the default (README, Performance).
//
// Validity: the neighbour pass invalidates both parts (new pairs, new
// positions) and fills the geometry; the momentum pass marks the forces
// valid. A pass that finds a part invalid fills it first with the same
// arithmetic (kernel, pair_force()) and proceeds as usual: this happens
// once, in the work pass of the first step after a restart (the checkpoint
// holds no per-pair values; the restored run rebuilds the same pairs from the
// same positions, so the refill is bitwise what the interrupted run stored).
#pragma once
#include <vector>

#include "core/types.hpp"

namespace sphlua {

// The policy of each dimension, fixed at compile time: 1-D and 2-D store,
// 3-D recomputes. Both integrators use it (the predictor-corrector's
// evaluations re-list the pairs, and the filter fills the store each time).
// The passes keep the other policy as a template argument, so that a test
// can show both give bitwise the same sums (tests/unit/test_pair_store.cpp).
template <int D>
inline constexpr bool kStorePairs = D < 3;

template <int D>
struct PairStore {
  using Vec = typename Dim<D>::Vec;
  std::vector<Real> W, F;     // per slot: W_ij and (dW/dr)/r (grad_i W_ij = F x_ij)
  std::vector<Vec> f, split;  // per slot: the momentum pass's pair force and fi - fj
  bool geometry = false;      // W, F belong to the current pairs and positions
  bool forces = false;        // f, split belong to the last momentum pass on these pairs

  void invalidate() { geometry = forces = false; }
};

}  // namespace sphlua
