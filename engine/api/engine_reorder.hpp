// Reordering the particles of Engine<D> along a Morton curve (included at
// the end of api/engine.cpp; the curve itself is particles/reorder.hpp).
//
// When: once in the constructor (before any ghost, pair or pass exists) and
// then in steps N, 2N, ... (N = SceneSpec::reorder_every) at the integrator's
// reorder point (StepContext::reorder_point: leapfrog after the work pass and
// the drift, predictor-corrector at the start of the step). A schedule in
// steps, not in neighbour-list rebuilds: the rebuilds of a run restarted from
// a checkpoint differ from the uninterrupted run's (a checkpoint forces one),
// and the reorders, which change the summation order, must not. A reorder
// costs one neighbour-list rebuild of its own (and the sort).
//
// What moves with the particles: every allocated field (visit_fields), id
// included. What refers to particle indices and is remapped: the cut contact
// pairs (keys i < j). What is dropped and rebuilt from the current positions:
// the pair list, the mirror ghosts (their sources are owned indices) and the
// per-slot pair store. Bodies stay contiguous (each is reordered within its
// range), hence the point passes' per-material index lists stay valid.
#pragma once
#include <algorithm>

#include "api/engine.hpp"
#include "particles/reorder.hpp"

namespace sphlua {

template <int D>
void Engine<D>::maybe_reorder() {
  if (scene_.reorder_every <= 0 || (step_ + 1) % scene_.reorder_every != 0) return;  // step_ + 1: this step
  const auto t0 = Clock::now();
  reorder_particles();
  add_time("reorder", seconds_since(t0));
}

template <int D>
void Engine<D>::reorder_particles() {
  const std::size_t n = P_.owned;
  if (n == 0) return;
  // Cells of one smoothing length: about one particle per cell at hdx 1.3,
  // so the curve orders particles, not only cells of the neighbour grid
  // (whose cells hold some 20 in 3-D, left in their old, maybe random, order).
  Real hmax = 0;
  for (std::size_t i = 0; i < n; ++i) hmax = std::max(hmax, P_.h[i]);
  const std::vector<int> order = morton_order<D>(P_.x, body_begin_, hmax);
  const std::vector<int> inv = permute_owned(P_, order);
  if (!cut_pairs_.empty()) {
    CutPairs moved;
    for (const auto& [key, r2] : cut_pairs_) {
      const int a = inv[key.first], b = inv[key.second];
      moved.emplace(std::pair<int, int>{std::min(a, b), std::max(a, b)}, r2);
    }
    cut_pairs_ = std::move(moved);
  }
  // The pair list (candidates and their reference positions) and the mirror
  // ghosts (sources are owned indices) belong to the old order: the next
  // neighbour stage rebuilds both, from the current positions, as a restart
  // from a checkpoint does.
  pairs_.invalidate();
  pair_store_.invalidate();
  ++reorders_;
}

}  // namespace sphlua
