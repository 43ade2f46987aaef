// Cell-linked-list neighbour search producing a symmetric pair list (i < j),
// with the kernel value and gradient factor stored per pair so that every
// pair pass of a force evaluation reads them instead of recomputing.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "core/types.hpp"

namespace sphlua {

template <int D>
struct Pair {
  using Vec = typename Dim<D>::Vec;
  int i, j;
  Real W;   // W(r_ij, h_ij)
  Real F;   // (dW/dr) / r: grad_i W_ij = F x_ij
  Vec xij;  // x_i - x_j
};

template <int D>
class PairList {
 public:
  using Vec = typename Dim<D>::Vec;

  std::vector<Pair<D>> pairs;

  // Rebuilds the list for positions x and smoothing lengths h, for a kernel
  // with compact support `support * h`. Only pairs with i < owned are kept:
  // entries past `owned` are ghosts, which act on owned particles but not on
  // each other.
  template <class Kernel>
  void build(const std::vector<Vec>& x, const std::vector<Real>& h, std::size_t owned) {
    const std::size_t n = x.size();
    pairs.clear();
    if (n == 0) return;
    const Real hmax = *std::max_element(h.begin(), h.end());
    const Real cell = Kernel::support * hmax;
    Vec lo = x[0], hi = x[0];
    for (const auto& p : x) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }

    std::array<long, 3> ncell{1, 1, 1};
    double total_cells = 1.0;  // in floating point: a far outlier makes the product overflow a long
    for (int d = 0; d < D; ++d) {
      const double span = (hi[d] - lo[d]) / cell;
      if (!(span < 1e15))
        throw std::runtime_error("neighbour search: particles spread over more than 1e15 cells; a particle has run away");
      ncell[d] = static_cast<long>(span) + 1;
      total_cells *= static_cast<double>(ncell[d]);
    }
    auto coord = [&](const Vec& p, int d) { return static_cast<long>((p[d] - lo[d]) / cell); };
    const bool dense = total_cells <= static_cast<double>(8 * n + 1024);
    // Dense grids use the linear cell index; sparse ones a hash of the cell
    // coordinates (collisions only merge cells, which the distance test sorts out).
    auto key_of = [&](long cx, long cy, long cz) -> long {
      if (dense) return (cz * ncell[1] + cy) * ncell[0] + cx;
      std::uint64_t k = static_cast<std::uint64_t>(cx) * 0x9E3779B97F4A7C15ull;
      k ^= static_cast<std::uint64_t>(cy) * 0xC2B2AE3D27D4EB4Full + (k << 6) + (k >> 2);
      k ^= static_cast<std::uint64_t>(cz) * 0x165667B19E3779F9ull + (k << 6) + (k >> 2);
      return static_cast<long>(k >> 1);
    };

    // Particles sorted by cell key; cells located through a start table when
    // the grid is small, a hash map when the bounding box is mostly empty.
    key_.resize(n);
    order_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      long c3[3] = {0, 0, 0};
      for (int d = 0; d < D; ++d) c3[d] = coord(x[k], d);
      key_[k] = key_of(c3[0], c3[1], c3[2]);
      order_[k] = static_cast<int>(k);
    }
    std::sort(order_.begin(), order_.end(), [&](int a, int b) {
      return key_[a] != key_[b] ? key_[a] < key_[b] : a < b;
    });
    const long total = dense ? ncell[0] * ncell[1] * ncell[2] : 0;
    sparse_.clear();
    if (dense) { start_.assign(total, 0); end_.assign(total, 0); }
    for (std::size_t s = 0; s < n;) {
      std::size_t e = s;
      const long k = key_[order_[s]];
      while (e < n && key_[order_[e]] == k) ++e;
      if (dense) { start_[k] = static_cast<long>(s); end_[k] = static_cast<long>(e); }
      else sparse_[k] = {static_cast<long>(s), static_cast<long>(e)};
      s = e;
    }

    const int ry = D >= 2 ? 1 : 0, rz = D >= 3 ? 1 : 0;
    for (std::size_t i = 0; i < owned; ++i) {
      long c3[3] = {0, 0, 0};
      for (int d = 0; d < D; ++d) c3[d] = coord(x[i], d);
      long seen[27];
      int nseen = 0;
      for (int dz = -rz; dz <= rz; ++dz)
        for (int dy = -ry; dy <= ry; ++dy)
          for (int dxo = -1; dxo <= 1; ++dxo) {
            const long cx = c3[0] + dxo, cy = c3[1] + dy, cz = c3[2] + dz;
            if (cx < 0 || cy < 0 || cz < 0 || cx >= ncell[0] || cy >= ncell[1] || cz >= ncell[2]) continue;
            const long k = key_of(cx, cy, cz);
            long b = 0, e = 0;
            if (dense) {
              b = start_[k]; e = end_[k];
            } else {
              // two neighbour cells hashing alike must not be visited twice
              if (std::find(seen, seen + nseen, k) != seen + nseen) continue;
              seen[nseen++] = k;
              auto it = sparse_.find(k);
              if (it == sparse_.end()) continue;
              b = it->second.first; e = it->second.second;
            }
            for (long s = b; s < e; ++s) {
              const int j = order_[s];
              if (j <= static_cast<int>(i)) continue;
              const Vec xij = x[i] - x[j];
              const Real r2 = xij.squaredNorm();
              const Real hij = 0.5 * (h[i] + h[j]);
              const Real reach = Kernel::support * hij;
              if (r2 >= reach * reach) continue;
              const Real r = std::sqrt(r2);
              const Real F = r > 0 ? Kernel::dWdr(r, hij) / r : 0.0;
              pairs.push_back({static_cast<int>(i), j, Kernel::W(r, hij), F, xij});
            }
          }
    }
  }

 private:
  std::vector<long> key_, start_, end_;
  std::vector<int> order_;
  std::unordered_map<long, std::pair<long, long>> sparse_;
};

}  // namespace sphlua
