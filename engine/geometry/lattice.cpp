// lattice_fill: shape -> particle positions on a cell-centred Cartesian lattice.
//
// Conventions:
//  * Sites are origin + (k + 1/2) dx, k integer (possibly negative), in the
//    first `dim` coordinates; the other coordinates are 0. Sites within the
//    shape's bounds, plus one layer of margin against round-off, are tested
//    (every shape's contains() implies its bounds).
//  * Order: x varies fastest, then y, then z (so 1-D output is increasing x,
//    and a 2-D rectangle comes out row by row).
//  * Membership is decided at the site nudged by +max(1e-9 dx, 1e-13 |p_i|)
//    in every used coordinate (the second term keeps the nudge above the
//    round-off of p far from the origin); the stored position is the
//    un-nudged site. The nudge depends only on the site, so two shapes filled
//    with the same origin and dx test exactly the same point. A site that lies
//    on a boundary "up to round-off" (e.g. 0.1 vs 0.09999999999999999) is thus
//    treated as lying on the +x/+y/+z side of it, whichever way the last bit
//    fell. Two shapes that touch along a face and are filled with the same
//    origin therefore never both claim a site, nor both miss it, and counts
//    such as "segment [0, 0.1], dx = 0.1/200 -> 200 points" are exact.
//  * Default origin = shape bounds lo: a body whose extents are multiples of
//    dx gets sites dx/2 inside each face, and two such bodies touching at a
//    face end up dx apart across it (interleaved, not overlapping). Bodies
//    that must share one global lattice should pass a common origin.
#include <algorithm>
#include <utility>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "geometry/lattice_bounds.hpp"
#include "geometry/shape.hpp"

namespace sphlua {
namespace {

using lattice_bounds::kMaxSites;
using lattice_bounds::nudged;

struct SiteRange {
  long k_lo[3] = {0, 0, 0};
  long k_hi[3] = {0, 0, 0};  // inclusive
  double sites = 1;
};

// The lattice indices the fill tests, within the shape's bounds plus one layer.
SiteRange site_range(const Shape& shape, int dim, double dx, const Vec3& origin) {
  if (dim < 1 || dim > 3)
    throw std::invalid_argument("lattice_fill: dim must be 1, 2 or 3 (got " + std::to_string(dim) + ")");
  if (!(dx > 0) || !std::isfinite(dx))
    throw std::invalid_argument("lattice_fill: dx must be > 0 (got " + std::to_string(dx) + ")");
  static const char* const axis[3] = {"x", "y", "z"};
  const Bounds b = shape.bounds();
  SiteRange r;
  for (int i = 0; i < dim; ++i) {
    if (!std::isfinite(origin[i]))
      throw std::invalid_argument(std::string("lattice_fill: origin ") + axis[i] + " must be finite");
    if (!std::isfinite(b.lo[i]) || !std::isfinite(b.hi[i]))
      throw std::invalid_argument(std::string("lattice_fill: shape bounds in ") + axis[i] + " are not finite");
    if (!(b.hi[i] > b.lo[i]))
      throw std::invalid_argument(std::string("lattice_fill: dim = ") + std::to_string(dim) +
                                  " but the shape has no extent in " + axis[i] +
                                  " (a lower-dimensional shape?)");
    // Sites with lo <= o + (k+1/2)dx <= hi, plus one on each side.
    const double a = std::ceil((b.lo[i] - origin[i]) / dx - 0.5) - 1;
    const double c = std::floor((b.hi[i] - origin[i]) / dx - 0.5) + 1;
    r.sites *= std::max(0.0, c - a + 1);
    if (!(std::abs(a) < 1e18 && std::abs(c) < 1e18)) r.sites = std::numeric_limits<double>::infinity();
    if (std::isinf(r.sites)) return r;  // the estimate is all a caller may ask of it
    r.k_lo[i] = static_cast<long>(a);
    r.k_hi[i] = static_cast<long>(c);
  }
  return r;
}

template <class Site>
void visit_sites(const Shape& shape, int dim, double dx, const Vec3& origin, Site&& site) {
  const SiteRange r = site_range(shape, dim, dx, origin);
  if (r.sites > kMaxSites)
    throw std::invalid_argument("lattice_fill: dx = " + std::to_string(dx) +
                                " gives more than 4e9 lattice sites over the shape's bounds (check dx)");
  Vec3 p{0, 0, 0};
  Vec3 q{0, 0, 0};
  for (long kz = r.k_lo[2]; kz <= r.k_hi[2]; ++kz) {
    if (dim > 2) {
      p[2] = origin[2] + (static_cast<double>(kz) + 0.5) * dx;
      q[2] = nudged(p[2], dx);
    }
    for (long ky = r.k_lo[1]; ky <= r.k_hi[1]; ++ky) {
      if (dim > 1) {
        p[1] = origin[1] + (static_cast<double>(ky) + 0.5) * dx;
        q[1] = nudged(p[1], dx);
      }
      for (long kx = r.k_lo[0]; kx <= r.k_hi[0]; ++kx) {
        p[0] = origin[0] + (static_cast<double>(kx) + 0.5) * dx;
        q[0] = nudged(p[0], dx);
        if (shape.contains(q)) site(p);
      }
    }
  }
}

}  // namespace

std::vector<Vec3> lattice_fill(const Shape& shape, int dim, double dx) {
  return lattice_fill(shape, dim, dx, shape.bounds().lo);
}

std::vector<Vec3> lattice_fill(const Shape& shape, int dim, double dx, const Vec3& origin) {
  std::vector<Vec3> out;
  visit_sites(shape, dim, dx, origin, [&](const Vec3& p) { out.push_back(p); });
  return out;
}

void lattice_visit(const Shape& shape, int dim, double dx, const Vec3& origin,
                   const std::function<void(const Vec3&)>& site) {
  visit_sites(shape, dim, dx, origin, site);
}

FillEstimate estimate_fill(const Shape& shape, int dim, double dx, const Vec3& origin) {
  const SiteRange r = site_range(shape, dim, dx, origin);
  FillEstimate e;
  e.sites = r.sites;
  e.particles = std::min(r.sites, shape.measure(dim) / std::pow(dx, dim));
  return e;
}

std::vector<std::size_t> shuffled_order(std::size_t n, std::uint64_t seed) {
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  std::uint64_t state = seed;
  auto next = [&state] {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  for (std::size_t k = n; k > 1; --k) std::swap(order[k - 1], order[next() % k]);
  return order;
}

void shuffle_points(std::vector<Vec3>& points, std::uint64_t seed) {
  const std::vector<std::size_t> order = shuffled_order(points.size(), seed);
  std::vector<Vec3> out(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) out[k] = points[order[k]];
  points = std::move(out);
}

}  // namespace sphlua
