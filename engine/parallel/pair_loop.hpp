// Loops of the passes over pairs and particles, threaded without atomics or
// locks. for_each_pair runs the near pairs of the even index blocks in
// parallel, then those of the odd blocks, then the far pairs serially (see
// neighbors/pair_list.hpp): no two threads ever write the same particle, and
// every particle's sum is taken in the same order for any thread count.
// The pair geometry (x_ij, W, grad W) is recomputed per visit, with the
// kernel of the list's last update as a compile-time type.
#pragma once
#include <algorithm>
#include <cstddef>

#include "neighbors/pair_list.hpp"

namespace sphlua {

// f(k, pair) for every pair; f may add to both pair.i and pair.j.
template <int D, class F>
void for_each_pair(const PairList<D>& pl, F&& f) {
  pl.with_kernel([&]<class K>(K) {
    const long nb = static_cast<long>(pl.blocks());
    const std::size_t bs = pl.block_size(), owned = pl.owned();
    for (long phase = 0; phase < 2; ++phase) {
#pragma omp parallel for schedule(dynamic, 1) if (nb > 2)
      for (long b = phase; b < nb; b += 2) {
        const std::size_t i1 = std::min(owned, (b + 1) * bs);
        for (std::size_t i = b * bs; i < i1; ++i) pl.template visit_near<K>(i, f);
      }
    }
    for (std::size_t i = 0; i < owned; ++i) pl.template visit_far<K>(i, f);
  });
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
