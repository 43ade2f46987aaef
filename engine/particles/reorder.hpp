// Reordering the owned particles along a space-filling curve (Morton, or
// Z-order, over a grid of cells), so that particles close in space are close
// in memory: the pair loops then find a particle's neighbours in the cache
// lines they have just read, whatever order the scene built them in.
//
// The order is computed per index range (one per body: bodies stay
// contiguous, and since a body has one material the per-material index
// lists of the point passes keep their sets). Within a range particles sort
// by (cell key, current index): deterministic, and a second reorder of
// unmoved particles changes nothing. Only [0, owned) moves; ghost rows are
// the caller's business (their sources are owned indices: remap them).
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/types.hpp"
#include "particles/field_visit.hpp"
#include "particles/particles.hpp"

namespace sphlua {

namespace detail {
// The bits of c spread to every D-th position (c < 2^(64/D)).
inline std::uint64_t spread_bits(std::uint64_t c, int D) {
  if (D == 1) return c;
  if (D == 2) {
    c &= 0xffffffffull;
    c = (c | (c << 16)) & 0x0000ffff0000ffffull;
    c = (c | (c << 8)) & 0x00ff00ff00ff00ffull;
    c = (c | (c << 4)) & 0x0f0f0f0f0f0f0f0full;
    c = (c | (c << 2)) & 0x3333333333333333ull;
    c = (c | (c << 1)) & 0x5555555555555555ull;
    return c;
  }
  c &= 0x1fffffull;
  c = (c | (c << 32)) & 0x1f00000000ffffull;
  c = (c | (c << 16)) & 0x1f0000ff0000ffull;
  c = (c | (c << 8)) & 0x100f00f00f00f00full;
  c = (c | (c << 4)) & 0x10c30c30c30c30c3ull;
  c = (c | (c << 2)) & 0x1249249249249249ull;
  return c;
}
}  // namespace detail

// Morton key of cell coordinates c (each < 2^(64/D)).
template <int D>
std::uint64_t morton_key(const std::array<std::uint64_t, 3>& c) {
  std::uint64_t k = 0;
  for (int d = 0; d < D; ++d) k |= detail::spread_bits(c[d], D) << d;
  return k;
}

// The new order of the owned particles: order[k] is the current index of
// the particle that goes to slot k. Each range [ranges[r], ranges[r + 1])
// is sorted by the Morton key of the particle's cell (cubes of side `cell`
// from the owned particles' lower corner; coarsened if the box spans more
// cells than the key holds).
template <int D>
std::vector<int> morton_order(const std::vector<typename Dim<D>::Vec>& x, const std::vector<std::size_t>& ranges,
                              Real cell) {
  using Vec = typename Dim<D>::Vec;
  const std::size_t n = ranges.empty() ? 0 : ranges.back();
  std::vector<int> order(n);
  if (n == 0) return order;
  Vec lo = x[0], hi = x[0];
  for (std::size_t i = 0; i < n; ++i) { lo = lo.cwiseMin(x[i]); hi = hi.cwiseMax(x[i]); }
  const double max_cells = std::ldexp(1.0, std::min(64 / D, 53)) - 1.0;  // per axis, exact in a double
  double c = cell;
  for (int d = 0; d < D; ++d) c = std::max(c, static_cast<double>(hi[d] - lo[d]) / max_cells);
  std::vector<std::pair<std::uint64_t, int>> key(n);
#pragma omp parallel for schedule(static) if (n > 16384)
  for (long i = 0; i < static_cast<long>(n); ++i) {
    std::array<std::uint64_t, 3> q{0, 0, 0};
    for (int d = 0; d < D; ++d) {
      const double s = std::floor((x[i][d] - lo[d]) / c);
      q[d] = static_cast<std::uint64_t>(std::clamp(s, 0.0, max_cells));
    }
    key[i] = {morton_key<D>(q), static_cast<int>(i)};
  }
  for (std::size_t r = 0; r + 1 < ranges.size(); ++r)
    std::sort(key.begin() + static_cast<long>(ranges[r]), key.begin() + static_cast<long>(ranges[r + 1]));
  for (std::size_t k = 0; k < n; ++k) order[k] = key[k].second;
  return order;
}

// Rows [first, first + order.size()) of every allocated field take the
// rows `order` lists (absolute indices within that range).
template <int D>
void permute_rows(Particles<D>& P, std::size_t first, const std::vector<int>& order) {
  const std::size_t n = order.size();
  visit_fields(P, [&](const char*, auto& f) {
    using T = typename std::decay_t<decltype(f)>::value_type;
    std::vector<T> tmp(n);
#pragma omp parallel for schedule(static) if (n > 16384)
    for (long k = 0; k < static_cast<long>(n); ++k) tmp[k] = f[order[k]];
    std::copy(tmp.begin(), tmp.end(), f.begin() + static_cast<long>(first));
  });
}

// Applies `order` (morton_order()) to every allocated field's owned rows;
// returns the inverse: inv[old index] = new index.
template <int D>
std::vector<int> permute_owned(Particles<D>& P, const std::vector<int>& order) {
  permute_rows(P, 0, order);
  std::vector<int> inv(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) inv[order[k]] = static_cast<int>(k);
  return inv;
}

// Mean |i - j| over the pairs f visits through for_each-like `pairs`: how
// far apart in memory neighbours are (tests, diagnostics).
template <class PairListT>
double mean_index_distance(const PairListT& pairs) {
  double sum = 0;
  long count = 0;
  pairs.for_each([&](std::size_t, const auto& pr) {
    sum += std::abs(static_cast<double>(pr.j) - static_cast<double>(pr.i));
    ++count;
  });
  return count ? sum / static_cast<double>(count) : 0.0;
}

}  // namespace sphlua
