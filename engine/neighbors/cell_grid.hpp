// Particles binned into cubic cells of a given size: a dense grid (counting
// sort over the linear cell index) when the bounding box is compact, a hash of
// the cell coordinates when it is mostly empty (a far outlier). visit() calls
// back every particle of the 3^D cells around a point, in a fixed order.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "core/types.hpp"

namespace sphlua {

template <int D>
class CellGrid {
 public:
  using Vec = typename Dim<D>::Vec;

  void bin(const std::vector<Vec>& x, Real cell) {
    const std::size_t n = x.size();
    cell_ = cell;
    lo_ = x[0];
    Vec hi = x[0];
    for (const auto& p : x) { lo_ = lo_.cwiseMin(p); hi = hi.cwiseMax(p); }
    ncell_ = {1, 1, 1};
    double total_cells = 1.0;  // in floating point: a far outlier makes the product overflow a long
    for (int d = 0; d < D; ++d) {
      const double span = (hi[d] - lo_[d]) / cell;
      if (!(span < 1e15))
        throw std::runtime_error("neighbour search: particles spread over more than 1e15 cells; a particle has run away");
      ncell_[d] = static_cast<long>(span) + 1;
      total_cells *= static_cast<double>(ncell_[d]);
    }
    dense_ = total_cells <= static_cast<double>(8 * n + 1024);

    key_.resize(n);
    order_.resize(n);
    for (std::size_t k = 0; k < n; ++k) key_[k] = key_of(coords(x[k]));
    sparse_.clear();
    if (dense_) {
      // counting sort: stable, so particles of a cell stay in index order
      const long total = ncell_[0] * ncell_[1] * ncell_[2];
      start_.assign(total + 1, 0);
      for (std::size_t k = 0; k < n; ++k) ++start_[key_[k] + 1];
      for (long c = 0; c < total; ++c) start_[c + 1] += start_[c];
      fill_.assign(start_.begin(), start_.end() - 1);
      for (std::size_t k = 0; k < n; ++k) order_[fill_[key_[k]]++] = static_cast<int>(k);
    } else {
      for (std::size_t k = 0; k < n; ++k) order_[k] = static_cast<int>(k);
      std::sort(order_.begin(), order_.end(), [&](int a, int b) {
        return key_[a] != key_[b] ? key_[a] < key_[b] : a < b;
      });
      for (std::size_t s = 0; s < n;) {
        std::size_t e = s;
        const long k = key_[order_[s]];
        while (e < n && key_[order_[e]] == k) ++e;
        sparse_[k] = {static_cast<long>(s), static_cast<long>(e)};
        s = e;
      }
    }
  }

  // f(j) for every particle j binned in the cells around p (p's own included).
  template <class F>
  void visit(const Vec& p, F&& f) const {
    const std::array<long, 3> c = coords(p);
    const int ry = D >= 2 ? 1 : 0, rz = D >= 3 ? 1 : 0;
    long seen[27];
    int nseen = 0;
    for (int dz = -rz; dz <= rz; ++dz)
      for (int dy = -ry; dy <= ry; ++dy)
        for (int dxo = -1; dxo <= 1; ++dxo) {
          const std::array<long, 3> q{c[0] + dxo, c[1] + dy, c[2] + dz};
          if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= ncell_[0] || q[1] >= ncell_[1] || q[2] >= ncell_[2]) continue;
          const long k = key_of(q);
          long b = 0, e = 0;
          if (dense_) {
            b = start_[k]; e = start_[k + 1];
          } else {
            // two neighbour cells hashing alike must not be visited twice
            if (std::find(seen, seen + nseen, k) != seen + nseen) continue;
            seen[nseen++] = k;
            auto it = sparse_.find(k);
            if (it == sparse_.end()) continue;
            b = it->second.first; e = it->second.second;
          }
          for (long s = b; s < e; ++s) f(order_[s]);
        }
  }

 private:
  std::array<long, 3> coords(const Vec& p) const {
    std::array<long, 3> c{0, 0, 0};
    for (int d = 0; d < D; ++d) c[d] = static_cast<long>((p[d] - lo_[d]) / cell_);
    return c;
  }
  // Dense grids use the linear cell index; sparse ones a hash of the cell
  // coordinates (collisions only merge cells, which the distance test sorts out).
  long key_of(const std::array<long, 3>& c) const {
    if (dense_) return (c[2] * ncell_[1] + c[1]) * ncell_[0] + c[0];
    std::uint64_t k = static_cast<std::uint64_t>(c[0]) * 0x9E3779B97F4A7C15ull;
    k ^= static_cast<std::uint64_t>(c[1]) * 0xC2B2AE3D27D4EB4Full + (k << 6) + (k >> 2);
    k ^= static_cast<std::uint64_t>(c[2]) * 0x165667B19E3779F9ull + (k << 6) + (k >> 2);
    return static_cast<long>(k >> 1);
  }

  Real cell_ = 1.0;
  Vec lo_;
  std::array<long, 3> ncell_{1, 1, 1};
  bool dense_ = true;
  std::vector<long> key_, start_, fill_;
  std::vector<int> order_;
  std::unordered_map<long, std::pair<long, long>> sparse_;
};

}  // namespace sphlua
