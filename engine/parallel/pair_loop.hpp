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
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <vector>

#include "neighbors/pair_list.hpp"
#include "neighbors/pair_store.hpp"
#include "kernels/kernel_batch.hpp"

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
  for_each_pair_with(pl, [&pl](std::size_t, int i, int j) { return pl.pair(i, j); }, f);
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

// ---- Row loops ----
// A row is one particle i and its pairs (i, j), j > i, in slot order. The
// hot passes give a row functor r with
//   r.begin(i) -> acc    (i's sums so far, and whatever of i it keeps),
//   r.pair(acc, k, pair) per pair of the row, adding to acc for i and to
//                        the arrays for j,
//   r.end(i, acc)        (stores i's sums back),
// so that i's sums stay in registers along its row instead of a load and a
// store per pair. Bitwise the same as the per-pair loops: j != i in i's row,
// so i's sums receive the same additions in the same order, only held
// elsewhere in between. The row functor and the geometry are copied into the
// flattened row function, where the compiler can keep their pointers out of
// memory that a store could change (particles/particle_view.hpp says why).

// The geometry of slot k from W and F kept in a PairStore: the subtraction
// of PairList::stored_pair(), so bitwise its pair. x: the positions the list
// was last updated with (the particles' x).
template <int D>
struct StoredGeometry {
  const typename Dim<D>::Vec* x;
  const Real* W;
  const Real* F;
  Pair<D> operator()(std::size_t k, int i, int j) const { return {i, j, W[k], F[k], x[i] - x[j]}; }
};

// The kernel's geometry: the arithmetic of PairList::pair(), so bitwise its
// pair. x, h: the positions and smoothing lengths the list was last updated
// with; ih: 1/h per particle (inverse_h()); wendland: the list's kernel
// (kernels/kernel_batch.hpp: a run-time choice, not a type). Where h_i = h_j
// (nearly every pair of a scene of one spacing) h_ij = (h_i + h_j)/2 is h_i
// exactly, so 1/h_ij is ih_i: one division per pair fewer, and the pair
// loops are bound by the divider (the kernel, W_F_r2, takes its square root
// and division only where the pair needs them).
template <int D>
struct KernelGeometry {
  const typename Dim<D>::Vec* x;
  const Real* h;
  const Real* ih;
  bool wendland;
  Pair<D> operator()(std::size_t, int i, int j) const {
    const typename Dim<D>::Vec xij = x[i] - x[j];
    const Real hi = h[i], hj = h[j];
    Real W, F;
    kernel_W_F_r2<D>(wendland, xij.squaredNorm(), hi == hj ? ih[i] : 1.0 / (0.5 * (hi + hj)), W, F);
    return {i, j, W, F, xij};
  }
};

// 1/h of every particle, for KernelGeometry (scratch of the pass).
inline const Real* inverse_h(const std::vector<Real>& h, std::vector<Real>& ih) {
  ih.resize(h.size());
  const long n = static_cast<long>(h.size());
#pragma omp parallel for schedule(static) if (n > 1024)
  for (long i = 0; i < n; ++i) ih[i] = 1.0 / h[i];
  return ih.data();
}

// The kernel's geometry of the particles' current x and h, for pair list pl.
template <int D, class PS>
KernelGeometry<D> kernel_geometry(const PairList<D>& pl, const PS& P, std::vector<Real>& ih) {
  return {P.x.data(), P.h.data(), inverse_h(P.h, ih), pl.wendland()};
}

// The kernel buffers of near_rows, one pair per thread for every pass and
// dimension (a row loop never runs inside another). One object, not one per
// instantiation of near_rows: a shared engine's static TLS block is then 48
// bytes instead of a pair for each of the ~100 row types, which glibc's
// static TLS reserve for dlopen'ed libraries (the Lua and Python modules,
// initial-exec TLS: cmake/package.cmake) cannot hold.
struct KernelScratch {
  std::vector<Real> w, f;  // grown once per thread, never per step
};
inline KernelScratch& kernel_scratch() {
  static thread_local KernelScratch scratch;
  return scratch;
}

template <class G>
struct IsKernelGeometry : std::false_type {};
template <int D>
struct IsKernelGeometry<KernelGeometry<D>> : std::true_type {};

// With the kernel's geometry, each row's kernel is evaluated first, for all
// its near pairs at once (kernels/kernel_batch.hpp: vectorised, bitwise
// W_F_r2), into a buffer of the thread that the pair loop then reads: the
// square roots and divisions of a row overlap instead of each waiting in
// the pair body for the loads before it. x_ij is taken twice, the same
// subtraction, so the pairs are bitwise KernelGeometry's.
template <int D, class G, class R>
[[gnu::flatten]] void near_rows(const PairList<D>& pl, std::size_t i0, std::size_t i1, const G& geom0, const R& row0) {
  const G geom = geom0;
  const R row = row0;
  if constexpr (IsKernelGeometry<G>::value) {
    KernelScratch& scratch = kernel_scratch();
    std::vector<Real>& wbuf = scratch.w;
    std::vector<Real>& fbuf = scratch.f;
    for (std::size_t i = i0; i < i1; ++i) {
      std::size_t n = 0;
      pl.visit_near_with(
          i,
          [&](std::size_t, int a, int b) {
            if (n == wbuf.size()) { wbuf.resize(2 * n + 64); fbuf.resize(2 * n + 64); }
            const Real ha = geom.h[a], hb = geom.h[b];
            wbuf[n] = (geom.x[a] - geom.x[b]).squaredNorm();
            fbuf[n] = ha == hb ? geom.ih[a] : 1.0 / (0.5 * (ha + hb));
            ++n;
            return 0;
          },
          [](std::size_t, int) {});
      kernel_W_F_r2_batch<D>(geom.wendland, wbuf.data(), fbuf.data(), n);
      const Real* W = wbuf.data();
      const Real* F = fbuf.data();
      std::size_t c = 0;
      auto acc = row.begin(i);
      pl.visit_near_with(
          i,
          [&](std::size_t, int a, int b) {
            const Pair<D> pr{a, b, W[c], F[c], geom.x[a] - geom.x[b]};
            ++c;
            return pr;
          },
          [&](std::size_t k, const Pair<D>& pr) { row.pair(acc, k, pr); });
      row.end(i, acc);
    }
  } else {
    for (std::size_t i = i0; i < i1; ++i) {
      auto acc = row.begin(i);
      pl.visit_near_with(i, geom, [&](std::size_t k, const Pair<D>& pr) { row.pair(acc, k, pr); });
      row.end(i, acc);
    }
  }
}

// Most particles have no far pair: a row is opened at its first one.
template <int D, class G, class R>
[[gnu::flatten]] void far_rows(const PairList<D>& pl, std::size_t owned, const G& geom0, const R& row0) {
  const G geom = geom0;
  const R row = row0;
  for (std::size_t i = 0; i < owned; ++i) {
    decltype(row.begin(i)) acc{};
    bool open = false;
    pl.visit_far_with(i, geom, [&](std::size_t k, const Pair<D>& pr) {
      if (!open) { acc = row.begin(i); open = true; }
      row.pair(acc, k, pr);
    });
    if (open) row.end(i, acc);
  }
}

// Every pair, by rows, in the order and with the threading of
// for_each_pair_with: the near pairs with `near`, the far ones with `far`.
// Near pairs join two owned particles of one body (neighbors/pair_list.hpp),
// so a pass gives them a row type without the terms of pairs between bodies
// or with ghosts (contact activity, per-body forces), which only the far
// rows, serial and about 1 % of the pairs, test at run time.
template <int D, class G, class RN, class RF>
void for_each_row_with(const PairList<D>& pl, const G& geom, const RN& near, const RF& far) {
  const long nb = static_cast<long>(pl.blocks());
  const std::size_t bs = pl.block_size(), owned = pl.owned();
  for (long phase = 0; phase < 2; ++phase) {
#pragma omp parallel for schedule(dynamic, 1) if (nb > 2)
    for (long b = phase; b < nb; b += 2)
      near_rows(pl, b * bs, std::min(owned, (b + 1) * bs), geom, near);
  }
  far_rows(pl, owned, geom, far);
}

// The same row type for near and far pairs (passes with no terms between bodies).
template <int D, class G, class R>
void for_each_row_with(const PairList<D>& pl, const G& geom, const R& row) {
  for_each_row_with(pl, geom, row, row);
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
