// Loops of the passes over pairs and particles, threaded without atomics or
// locks in the pair loop. for_each_pair runs the near pairs of the even index
// blocks in parallel, then those of the odd blocks, then the far pairs serially (see
// neighbors/pair_list.hpp): no two threads ever write the same particle, and
// every particle's sum is taken in the same order for any thread count.
// The pair geometry (x_ij, W, grad W) is recomputed per visit, with the
// kernel of the list's last update as a compile-time type, or (the "store"
// policy) W and grad W are read from a PairStore filled by an earlier pass.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>

#include "neighbors/pair_list.hpp"
#include "neighbors/pair_store.hpp"
#include "parallel/threads.hpp"

namespace sphlua {

// f(k, geom(k, i, j)) for every pair; f may add to both pair.i and pair.j.
// Block b writes particles of blocks b and b + 1, so odd block o may run
// once even blocks o - 1 and o + 1 are done, and every particle then gets
// its sums in the order of the serial loop (even blocks, then odd ones) for
// any thread count. The blocks are handed out in that order from a counter
// and an odd block waits for its two even neighbours' marks: no barrier
// between the even and the odd blocks (a thread left idle at the end of
// the even ones, as before with a barrier there, starts on the odd ones).
// A wait cannot deadlock: the blocks waited for were handed out earlier,
// to running threads that wait for nothing.
template <int D, class G, class F>
void for_each_pair_with(const PairList<D>& pl, G&& geom, F&& f) {
  const long nb = static_cast<long>(pl.blocks());
  const std::size_t bs = pl.block_size(), owned = pl.owned();
  const long even = (nb + 1) / 2;
  auto block = [&](long t) {
    const long b = t < even ? 2 * t : 2 * (t - even) + 1;
    const std::size_t i1 = std::min(owned, static_cast<std::size_t>(b + 1) * bs);
    for (std::size_t i = static_cast<std::size_t>(b) * bs; i < i1; ++i) pl.visit_near_with(i, geom, f);
    return b;
  };
  if (nb <= 2 || threads() == 1) {
    for (long t = 0; t < nb; ++t) block(t);
  } else {
    std::atomic<long>* marks = pl.block_marks();
    const long mark = pl.next_mark();
    std::atomic<long> next{0};
#pragma omp parallel
    for (long t; (t = next.fetch_add(1, std::memory_order_relaxed)) < nb;) {
      if (t >= even) {
        const long b = 2 * (t - even) + 1;
        for (int spin = 0; marks[b - 1].load(std::memory_order_acquire) != mark ||
                           (b + 1 < nb && marks[b + 1].load(std::memory_order_acquire) != mark);
             ++spin)
          if (spin > 64) std::this_thread::yield();
      }
      const long b = block(t);
      if (b % 2 == 0) marks[b].store(mark, std::memory_order_release);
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
