// Solid shapes for building bodies, and the lattice fill that turns a shape
// into particle positions. Dimension-agnostic: points are Vec3, unused
// components are zero.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "../api/scene.hpp"  // relative: the installed tree has the same layout

namespace sphlua {

struct Bounds {
  Vec3 lo{0, 0, 0};
  Vec3 hi{0, 0, 0};
};

class Shape {
 public:
  virtual ~Shape() = default;
  virtual bool contains(const Vec3& p) const = 0;
  virtual Bounds bounds() const = 0;
  // Length, area or volume in the first `dim` coordinates, for estimating a
  // fill before it runs: exact for the primitives, an upper bound for
  // unions (the parts' sum), differences (the first shape's) and predicates
  // (their box's: nothing else is known before their calls).
  virtual double measure(int dim) const;
};
using ShapePtr = std::shared_ptr<const Shape>;

ShapePtr make_segment(double x0, double x1);                            // 1-D
ShapePtr make_rectangle(const Vec3& lo, const Vec3& hi);                // 2-D
ShapePtr make_box(const Vec3& lo, const Vec3& hi);                      // 3-D
ShapePtr make_disc(const Vec3& centre, double radius);                  // 2-D
ShapePtr make_ring(const Vec3& centre, double r_inner, double r_outer); // 2-D
ShapePtr make_sphere(const Vec3& centre, double radius);                // 3-D
// Cylinder from `base` along unit `axis`, given length and radius (3-D).
ShapePtr make_cylinder(const Vec3& base, const Vec3& axis, double radius, double length);
ShapePtr make_union(std::vector<ShapePtr> parts);
ShapePtr make_difference(ShapePtr a, ShapePtr b);  // a minus b
// Arbitrary predicate over the box [lo, hi] (the deck's Lua function, wrapped).
ShapePtr make_predicate(const Bounds& box, std::function<bool(const Vec3&)> inside);

// Cartesian lattice with spacing dx, points at cell centres lo + (k + 1/2) dx,
// restricted to `dim` coordinates, keeping those the shape contains.
// The lattice is anchored at `origin` (default: the shape's lower bound) so
// that two touching bodies get interleaving, not overlapping, particles.
std::vector<Vec3> lattice_fill(const Shape& shape, int dim, double dx);
std::vector<Vec3> lattice_fill(const Shape& shape, int dim, double dx, const Vec3& origin);
// The same sites, handed to `site` one by one instead of stored (a dry run
// counts a body without holding its particles).
void lattice_visit(const Shape& shape, int dim, double dx, const Vec3& origin,
                   const std::function<void(const Vec3&)>& site);

// What a fill will cost, known before it runs: the lattice sites it tests
// (those in the shape's bounds, plus one layer) and the particles it is
// expected to make, the shape's measure / dx^dim (at most the sites).
struct FillEstimate {
  double sites = 0;
  double particles = 0;
};
// Throws std::invalid_argument as lattice_fill does for a bad dx, origin or bounds.
FillEstimate estimate_fill(const Shape& shape, int dim, double dx, const Vec3& origin);
// The points in a pseudo-random order from `seed` (Fisher-Yates over a
// splitmix64 stream: the same on every platform). For scenes stored in an
// order unrelated to space (benchmarks and tests of the particle reorder).
std::vector<std::size_t> shuffled_order(std::size_t n, std::uint64_t seed);
void shuffle_points(std::vector<Vec3>& points, std::uint64_t seed);

}  // namespace sphlua
