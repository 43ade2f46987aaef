// Shape factories. Boundary convention (see lattice.cpp for why it rarely
// matters): boxes are half-open [lo, hi) in each coordinate they use, discs,
// spheres and cylinders are open (r < R), rings are r_inner <= r < r_outer,
// so that a disc of radius R and a ring starting at R share no point.
// Unused coordinates are ignored by contains() and are 0 in bounds().
#include "geometry/shape.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace sphlua {
namespace {

[[noreturn]] void bad(const char* fn, const char* param, const std::string& why) {
  throw std::invalid_argument(std::string(fn) + ": " + param + " " + why);
}

void require_finite(const char* fn, const char* param, double v) {
  if (!std::isfinite(v)) bad(fn, param, "must be finite (got " + std::to_string(v) + ")");
}

void require_positive(const char* fn, const char* param, double v) {
  // `!(v > 0)` also rejects NaN.
  if (!(v > 0) || !std::isfinite(v)) bad(fn, param, "must be > 0 (got " + std::to_string(v) + ")");
}

// lo < hi in the first n coordinates.
void require_ordered(const char* fn, const Vec3& lo, const Vec3& hi, int n) {
  static const char* const axis[3] = {"x", "y", "z"};
  for (int i = 0; i < n; ++i) {
    require_finite(fn, "lo", lo[i]);
    require_finite(fn, "hi", hi[i]);
    if (!(lo[i] < hi[i]))
      bad(fn, "hi", std::string("must exceed lo in ") + axis[i] + " (lo = " + std::to_string(lo[i]) +
                        ", hi = " + std::to_string(hi[i]) + ")");
  }
}

double sq(double v) { return v * v; }

constexpr double kPi = 3.14159265358979323846;

// Axis-aligned box using the first n coordinates (segment n=1, rectangle 2, box 3).
class AlignedBox final : public Shape {
 public:
  AlignedBox(const Vec3& lo, const Vec3& hi, int n) : n_(n) {
    for (int i = 0; i < n; ++i) {
      b_.lo[i] = lo[i];
      b_.hi[i] = hi[i];
    }
  }
  bool contains(const Vec3& p) const override {
    for (int i = 0; i < n_; ++i)
      if (!(p[i] >= b_.lo[i] && p[i] < b_.hi[i])) return false;
    return true;
  }
  Bounds bounds() const override { return b_; }

 private:
  Bounds b_;
  int n_;
};

// Ball in the first n coordinates (disc n=2, sphere n=3), optionally hollow.
class Ball final : public Shape {
 public:
  Ball(const Vec3& c, double r_inner, double r_outer, int n)
      : c_(c), ri2_(sq(r_inner)), ro2_(sq(r_outer)), ro_(r_outer), n_(n) {}
  bool contains(const Vec3& p) const override {
    double r2 = 0;
    for (int i = 0; i < n_; ++i) r2 += sq(p[i] - c_[i]);
    return r2 >= ri2_ && r2 < ro2_;
  }
  Bounds bounds() const override {
    Bounds b;
    for (int i = 0; i < n_; ++i) {
      b.lo[i] = c_[i] - ro_;
      b.hi[i] = c_[i] + ro_;
    }
    return b;
  }
  double measure(int dim) const override {
    if (dim != n_) return Shape::measure(dim);
    const double ri = std::sqrt(ri2_);
    return n_ == 2 ? kPi * (ro2_ - ri2_) : 4.0 / 3.0 * kPi * (ro_ * ro2_ - ri * ri2_);
  }

 private:
  Vec3 c_;
  double ri2_, ro2_, ro_;
  int n_;
};

class Cylinder final : public Shape {
 public:
  Cylinder(const Vec3& base, const Vec3& unit_axis, double radius, double length)
      : base_(base), a_(unit_axis), r_(radius), len_(length) {}
  bool contains(const Vec3& p) const override {
    Vec3 d{p[0] - base_[0], p[1] - base_[1], p[2] - base_[2]};
    const double s = d[0] * a_[0] + d[1] * a_[1] + d[2] * a_[2];
    if (!(s >= 0 && s < len_)) return false;
    const double radial2 = sq(d[0] - s * a_[0]) + sq(d[1] - s * a_[1]) + sq(d[2] - s * a_[2]);
    return radial2 < r_ * r_;
  }
  double measure(int dim) const override { return dim == 3 ? kPi * r_ * r_ * len_ : Shape::measure(dim); }
  // Exact box of the two end discs: a disc of radius r normal to a reaches
  // r*sqrt(1 - a_i^2) along coordinate i.
  Bounds bounds() const override {
    Bounds b;
    for (int i = 0; i < 3; ++i) {
      const double e = r_ * std::sqrt(std::max(0.0, 1.0 - a_[i] * a_[i]));
      const double top = base_[i] + len_ * a_[i];
      b.lo[i] = std::min(base_[i], top) - e;
      b.hi[i] = std::max(base_[i], top) + e;
    }
    return b;
  }

 private:
  Vec3 base_, a_;
  double r_, len_;
};

class Union final : public Shape {
 public:
  explicit Union(std::vector<ShapePtr> parts) : parts_(std::move(parts)) {
    b_ = parts_.front()->bounds();
    for (const auto& s : parts_) {
      const Bounds o = s->bounds();
      for (int i = 0; i < 3; ++i) {
        b_.lo[i] = std::min(b_.lo[i], o.lo[i]);
        b_.hi[i] = std::max(b_.hi[i], o.hi[i]);
      }
    }
  }
  bool contains(const Vec3& p) const override {
    for (const auto& s : parts_)
      if (s->contains(p)) return true;
    return false;
  }
  Bounds bounds() const override { return b_; }
  double measure(int dim) const override {
    double sum = 0;
    for (const auto& s : parts_) sum += s->measure(dim);
    return std::min(sum, Shape::measure(dim));
  }

 private:
  std::vector<ShapePtr> parts_;
  Bounds b_;
};

class Difference final : public Shape {
 public:
  Difference(ShapePtr a, ShapePtr b) : a_(std::move(a)), b_(std::move(b)) {}
  bool contains(const Vec3& p) const override { return a_->contains(p) && !b_->contains(p); }
  Bounds bounds() const override { return a_->bounds(); }  // conservative: b only removes
  double measure(int dim) const override { return a_->measure(dim); }

 private:
  ShapePtr a_, b_;
};

// The box is [lo, hi) in the coordinates where it has extent; a degenerate
// coordinate (lo == hi, e.g. z of a 2-D deck) is not constrained.
class Predicate final : public Shape {
 public:
  Predicate(const Bounds& box, std::function<bool(const Vec3&)> inside)
      : box_(box), inside_(std::move(inside)) {}
  bool contains(const Vec3& p) const override {
    for (int i = 0; i < 3; ++i)
      if (box_.hi[i] > box_.lo[i] && !(p[i] >= box_.lo[i] && p[i] < box_.hi[i])) return false;
    return inside_(p);
  }
  Bounds bounds() const override { return box_; }

 private:
  Bounds box_;
  std::function<bool(const Vec3&)> inside_;
};

}  // namespace

double Shape::measure(int dim) const {
  const Bounds b = bounds();
  double m = 1;
  for (int i = 0; i < dim && i < 3; ++i) m *= std::max(0.0, b.hi[i] - b.lo[i]);
  return m;
}

ShapePtr make_segment(double x0, double x1) {
  require_finite("segment", "x0", x0);
  require_finite("segment", "x1", x1);
  if (!(x0 < x1))
    bad("segment", "x1", "must exceed x0 (x0 = " + std::to_string(x0) + ", x1 = " + std::to_string(x1) + ")");
  return std::make_shared<AlignedBox>(Vec3{x0, 0, 0}, Vec3{x1, 0, 0}, 1);
}

ShapePtr make_rectangle(const Vec3& lo, const Vec3& hi) {
  require_ordered("rectangle", lo, hi, 2);
  return std::make_shared<AlignedBox>(lo, hi, 2);
}

ShapePtr make_box(const Vec3& lo, const Vec3& hi) {
  require_ordered("box", lo, hi, 3);
  return std::make_shared<AlignedBox>(lo, hi, 3);
}

ShapePtr make_disc(const Vec3& centre, double radius) {
  for (int i = 0; i < 2; ++i) require_finite("disc", "centre", centre[i]);
  require_positive("disc", "radius", radius);
  return std::make_shared<Ball>(Vec3{centre[0], centre[1], 0}, 0.0, radius, 2);
}

ShapePtr make_ring(const Vec3& centre, double r_inner, double r_outer) {
  for (int i = 0; i < 2; ++i) require_finite("ring", "centre", centre[i]);
  require_positive("ring", "r_outer", r_outer);
  if (!(r_inner >= 0)) bad("ring", "r_inner", "must be >= 0 (got " + std::to_string(r_inner) + ")");
  if (!(r_inner < r_outer))
    bad("ring", "r_inner",
        "must be less than r_outer (r_inner = " + std::to_string(r_inner) + ", r_outer = " + std::to_string(r_outer) + ")");
  return std::make_shared<Ball>(Vec3{centre[0], centre[1], 0}, r_inner, r_outer, 2);
}

ShapePtr make_sphere(const Vec3& centre, double radius) {
  for (int i = 0; i < 3; ++i) require_finite("sphere", "centre", centre[i]);
  require_positive("sphere", "radius", radius);
  return std::make_shared<Ball>(centre, 0.0, radius, 3);
}

ShapePtr make_cylinder(const Vec3& base, const Vec3& axis, double radius, double length) {
  for (int i = 0; i < 3; ++i) {
    require_finite("cylinder", "base", base[i]);
    require_finite("cylinder", "axis", axis[i]);
  }
  require_positive("cylinder", "radius", radius);
  require_positive("cylinder", "length", length);
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  if (!(n > 0)) bad("cylinder", "axis", "must be a non-zero vector");
  return std::make_shared<Cylinder>(base, Vec3{axis[0] / n, axis[1] / n, axis[2] / n}, radius, length);
}

ShapePtr make_union(std::vector<ShapePtr> parts) {
  if (parts.empty()) bad("union", "parts", "must not be empty");
  for (const auto& s : parts)
    if (!s) bad("union", "parts", "must not contain a null shape");
  return std::make_shared<Union>(std::move(parts));
}

ShapePtr make_difference(ShapePtr a, ShapePtr b) {
  if (!a) bad("difference", "a", "must not be null");
  if (!b) bad("difference", "b", "must not be null");
  return std::make_shared<Difference>(std::move(a), std::move(b));
}

ShapePtr make_predicate(const Bounds& box, std::function<bool(const Vec3&)> inside) {
  for (int i = 0; i < 3; ++i) {
    require_finite("predicate", "box", box.lo[i]);
    require_finite("predicate", "box", box.hi[i]);
    if (box.hi[i] < box.lo[i]) bad("predicate", "box", "must have hi >= lo in every coordinate");
  }
  if (!(box.hi[0] > box.lo[0])) bad("predicate", "box", "must have a non-zero extent in x");
  if (!inside) bad("predicate", "inside", "must be a callable");
  return std::make_shared<Predicate>(box, std::move(inside));
}

}  // namespace sphlua
