#include "geometry/coincident.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>
#include <utility>

namespace sphlua {

namespace {

struct Box {
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
};

Box bounds_of(const std::vector<Vec3>& x, int dim) {
  Box b;
  for (int d = 0; d < dim; ++d) {
    b.lo[d] = std::numeric_limits<double>::infinity();
    b.hi[d] = -std::numeric_limits<double>::infinity();
  }
  for (const Vec3& p : x)
    for (int d = 0; d < dim; ++d) {
      b.lo[d] = std::min(b.lo[d], p[d]);
      b.hi[d] = std::max(b.hi[d], p[d]);
    }
  return b;
}

bool inside(const Vec3& p, const Box& b, int dim) {
  for (int d = 0; d < dim; ++d)
    if (!(p[d] >= b.lo[d] && p[d] <= b.hi[d])) return false;
  return true;
}

}  // namespace

std::optional<Coincidence> find_coincident(const std::vector<BodySpec>& bodies, int dim, double fraction) {
  if (bodies.size() < 2) return std::nullopt;
  std::vector<Box> box;
  box.reserve(bodies.size());
  for (const auto& b : bodies) box.push_back(bounds_of(b.x, dim));

  for (std::size_t a = 0; a < bodies.size(); ++a)
    for (std::size_t b = a + 1; b < bodies.size(); ++b) {
      if (bodies[a].x.empty() || bodies[b].x.empty()) continue;
      const double eps = fraction * std::min(bodies[a].dx, bodies[b].dx);
      if (!(eps > 0) || !std::isfinite(eps)) continue;
      // The overlap of the two boxes, grown by eps: only particles in it can pair up.
      Box o;
      bool overlap = true;
      double extent = 0;
      for (int d = 0; d < dim; ++d) {
        o.lo[d] = std::max(box[a].lo[d], box[b].lo[d]) - eps;
        o.hi[d] = std::min(box[a].hi[d], box[b].hi[d]) + eps;
        overlap = overlap && o.lo[d] <= o.hi[d];
        extent = std::max(extent, o.hi[d] - o.lo[d]);
      }
      if (!overlap) continue;
      // Cells of size >= eps: a particle within eps of p lies in p's cell or
      // a neighbouring one. Both bodies' particles in the overlap, sorted by
      // cell, are swept together once per neighbour offset: adding an offset
      // to every cell keeps their order, so each sweep is a merge. A cell is
      // packed into 21 bits per axis (index + 1, so that an offset of -1
      // never borrows from the next axis).
      constexpr double kCells = double((1 << 21) - 3);
      const double cell = std::max(eps, extent / kCells);
      auto cells_of = [&](const std::vector<Vec3>& x) {
        std::vector<std::pair<std::uint64_t, std::uint32_t>> out;
        for (std::size_t i = 0; i < x.size(); ++i) {
          if (!inside(x[i], o, dim)) continue;
          std::uint64_t key = 0;
          for (int d = dim - 1; d >= 0; --d) {
            const double k = std::min(kCells, std::max(0.0, std::floor((x[i][d] - o.lo[d]) / cell)));
            key = (key << 21) | (static_cast<std::uint64_t>(k) + 1);
          }
          out.emplace_back(key, static_cast<std::uint32_t>(i));
        }
        std::sort(out.begin(), out.end());
        return out;
      };
      const auto ca = cells_of(bodies[a].x);
      if (ca.empty()) continue;
      const auto cb = cells_of(bodies[b].x);
      if (cb.empty()) continue;

      std::optional<Coincidence> found;
      std::vector<unsigned char> hit;  // body b's particles already counted
      int offsets = 1;
      for (int d = 0; d < dim; ++d) offsets *= 3;
      for (int code = 0; code < offsets; ++code) {
        std::int64_t delta = 0;  // the offset, packed as the keys are
        for (int d = 0, c = code; d < dim; ++d, c /= 3) delta += static_cast<std::int64_t>(c % 3 - 1) << (21 * d);
        auto shifted = [delta](std::uint64_t k) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(k) + delta); };
        std::size_t i = 0, j = 0;
        while (i < ca.size() && j < cb.size()) {
          const std::uint64_t ka = shifted(ca[i].first);
          if (ka < cb[j].first) { ++i; continue; }
          if (cb[j].first < ka) { ++j; continue; }
          // One cell of a (shifted) against one cell of b.
          std::size_t j_end = j;
          while (j_end < cb.size() && cb[j_end].first == ka) ++j_end;
          for (; i < ca.size() && shifted(ca[i].first) == ka; ++i) {
            const Vec3& p = bodies[a].x[ca[i].second];
            for (std::size_t q = j; q < j_end; ++q) {
              const std::size_t jb = cb[q].second;
              const Vec3& x = bodies[b].x[jb];
              double r2 = 0;
              for (int d = 0; d < dim; ++d) r2 += (p[d] - x[d]) * (p[d] - x[d]);
              if (!(r2 < eps * eps)) continue;
              if (!found) {
                found = Coincidence{a, b, 0, jb, x};
                hit.assign(bodies[b].x.size(), 0);
              }
              if (!hit[jb]) {
                hit[jb] = 1;
                ++found->count;
                if (jb < found->particle_b) {
                  found->particle_b = jb;
                  found->where = x;
                }
              }
            }
          }
          j = j_end;
        }
      }
      if (found) return found;
    }
  return std::nullopt;
}

}  // namespace sphlua
