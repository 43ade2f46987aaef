// Loops of the passes over pairs and particles, threaded without atomics or
// locks. for_each_pair runs the near pairs of the even index blocks in
// parallel, then those of the odd blocks, then the far pairs serially (see
// neighbors/pair_list.hpp): no two threads ever write the same particle, and
// every particle's sum is taken in the same order for any thread count.
// The pair geometry (x_ij, W, grad W) is recomputed per visit, with the
// kernel of the list's last update as a compile-time type, or (the "store"
// policy) W and grad W are read from a PairStore filled by an earlier pass.
#pragma once
#include <algorithm>
#include <cstddef>

#include "neighbors/pair_list.hpp"
#include "neighbors/pair_store.hpp"

namespace sphlua {

// f(k, geom(k, i, j)) for every pair; f may add to both pair.i and pair.j.
template <int D, class G, class F>
void for_each_pair_with(const PairList<D>& pl, G&& geom, F&& f) {
  const long nb = static_cast<long>(pl.blocks());
  const std::size_t bs = pl.block_size(), owned = pl.owned();
  for (long phase = 0; phase < 2; ++phase) {
#pragma omp parallel for schedule(dynamic, 1) if (nb > 2)
    for (long b = phase; b < nb; b += 2) {
      const std::size_t i1 = std::min(owned, (b + 1) * bs);
      for (std::size_t i = b * bs; i < i1; ++i) pl.visit_near_with(i, geom, f);
    }
  }
  for (std::size_t i = 0; i < owned; ++i) pl.visit_far_with(i, geom, f);
}

// f(k, pair) for every pair, its geometry from the kernel.
template <int D, class F>
void for_each_pair(const PairList<D>& pl, F&& f) {
  pl.with_kernel([&]<class K>(K) {
    for_each_pair_with(pl, [&pl](std::size_t, int i, int j) { return pl.template pair<K>(i, j); }, f);
  });
}

// f(k, pair) for every pair, W and F read from the store (neighbors/pair_store.hpp),
// which must hold this pair list's geometry.
template <int D, class F>
void for_each_stored_pair(const PairList<D>& pl, const PairStore<D>& st, F&& f) {
  const Real* W = st.W.data();
  const Real* Fk = st.F.data();
  for_each_pair_with(pl, [&pl, W, Fk](std::size_t k, int i, int j) { return pl.stored_pair(i, j, W[k], Fk[k]); }, f);
}

// Fills the store's geometry from the kernel unless it is valid (after a
// restart, or when no continuity pass has run on these pairs).
template <int D>
void ensure_geometry(const PairList<D>& pl, PairStore<D>& st) {
  if (st.geometry) return;
  st.W.resize(pl.slots());
  st.F.resize(pl.slots());
  for_each_pair(pl, [&](std::size_t k, const Pair<D>& pr) { st.W[k] = pr.W; st.F[k] = pr.F; });
  st.geometry = true;
}

// f(i) for i in [0, n), statically split: for loops whose iterations are independent.
template <class F>
void for_each_particle(std::size_t n, F&& f) {
  const long m = static_cast<long>(n);
#pragma omp parallel for schedule(static) if (m > 1024)
  for (long i = 0; i < m; ++i) f(static_cast<std::size_t>(i));
}

// The smallest i in [0, n) with pred(i), or n: a parallel scan whose answer
// does not depend on the thread count (for the guards' diagnosis).
template <class Pred>
std::size_t first_particle_where(std::size_t n, Pred&& pred) {
  const long m = static_cast<long>(n);
  long first = m;
#pragma omp parallel for schedule(static) reduction(min : first) if (m > 4096)
  for (long i = 0; i < m; ++i)
    if (i < first && pred(static_cast<std::size_t>(i))) first = i;
  return static_cast<std::size_t>(first);
}

}  // namespace sphlua
