// Rotated and close-packed lattices (geometry/lattice.hpp); the axis-aligned
// cubic fill stays in lattice.cpp, and an unrotated cubic spec goes there.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "geometry/lattice.hpp"
#include "geometry/lattice_bounds.hpp"
#include "geometry/shape.hpp"

namespace sphlua {
namespace {

using lattice_bounds::kMaxSites;
using lattice_bounds::nudged;
constexpr double kPi = 3.14159265358979323846;

// Spacing of the lattice frame's rows (cx along a row, cy between rows, cz
// between layers) and the fractional offsets of row j in layer l.
struct Geometry {
  double cx, cy, cz;
  LatticeKind kind;
  double fx(long j, long l) const {
    const long jp = ((j % 2) + 2) % 2, lp = ((l % 2) + 2) % 2;
    switch (kind) {
      case LatticeKind::Cubic: return 0.5;
      case LatticeKind::Hexagonal: return 0.5 + 0.5 * static_cast<double>(jp);
      case LatticeKind::Fcc: return 0.25 + 0.5 * static_cast<double>((jp + lp) % 2);
      case LatticeKind::Hcp: return 0.5 + 0.5 * static_cast<double>(jp) + 0.5 * static_cast<double>(lp);
      case LatticeKind::Shells: return 0.5;  // not a grid: shell_fill
    }
    return 0.5;
  }
  double fy(long l) const {
    if (kind == LatticeKind::Hcp && ((l % 2) + 2) % 2 == 1) return 0.5 + 1.0 / 3.0;
    return 0.5;
  }
};

Geometry geometry(LatticeKind kind, double dx) {
  const double r3 = std::sqrt(3.0);
  switch (kind) {
    case LatticeKind::Cubic: return {dx, dx, dx, kind};
    case LatticeKind::Hexagonal: return {dx, 0.5 * r3 * dx, dx, kind};
    case LatticeKind::Fcc: return {std::sqrt(2.0) * dx, dx / std::sqrt(2.0), dx / std::sqrt(2.0), kind};
    case LatticeKind::Hcp: return {dx, 0.5 * r3 * dx, std::sqrt(2.0 / 3.0) * dx, kind};
    case LatticeKind::Shells: return {dx, dx, dx, kind};
  }
  return {dx, dx, dx, kind};
}

Rotation multiply(const Rotation& a, const Rotation& b) {
  Rotation c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += a[i][k] * b[k][j];
      c[i][j] = s;
    }
  return c;
}

// The site s of the unrotated lattice, rotated by R about the origin, kept
// when the shape contains it (decided at a nudged copy, so that a site on the
// shape's boundary is decided the same way at every rotation and kind).
void keep_site(const Shape& shape, int dim, double dx, const Rotation& R, const Vec3& origin, const Vec3& s,
               std::vector<Vec3>& out) {
  Vec3 p{0, 0, 0}, q{0, 0, 0};
  for (int d = 0; d < dim; ++d) {
    double w = 0;
    for (int c = 0; c < dim; ++c) w += R[d][c] * s[c];
    p[d] = origin[d] + w;
    q[d] = nudged(p[d], dx);
  }
  if (shape.contains(q)) out.push_back(p);
}

// Concentric circles or spheres about the origin (lattice.hpp), kept where
// the shape contains them.
std::vector<Vec3> shell_fill(const Shape& shape, int dim, double dx, const Rotation& R, const Vec3& origin) {
  const Bounds b = shape.bounds();
  double reach2 = 0;  // the farthest corner of the bounds from the origin
  for (int corner = 0; corner < (1 << dim); ++corner) {
    double r2 = 0;
    for (int d = 0; d < dim; ++d) {
      const double w = ((corner >> d) & 1 ? b.hi[d] : b.lo[d]) - origin[d];
      r2 += w * w;
    }
    reach2 = std::max(reach2, r2);
  }
  const double reach = std::sqrt(reach2);
  const long shells = static_cast<long>(std::ceil(reach / dx)) + 1;
  double sites = 0;
  for (long k = 0; k < shells; ++k) {
    const double r = (static_cast<double>(k) + 0.5) * dx;
    sites += dim == 2 ? 2 * kPi * r / dx : 4 * kPi * r * r / (dx * dx);
  }
  if (sites > kMaxSites)
    throw std::invalid_argument("lattice_fill: dx = " + std::to_string(dx) +
                                " gives more than 4e9 shell sites over the shape's bounds (check dx)");
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  std::vector<Vec3> out;
  Vec3 s{0, 0, 0};
  for (long k = 0; k < shells; ++k) {
    const double r = (static_cast<double>(k) + 0.5) * dx;
    const long count = std::max(1L, std::lround(dim == 2 ? 2 * kPi * r / dx : 4 * kPi * r * r / (dx * dx)));
    for (long i = 0; i < count; ++i) {
      if (dim == 2) {
        const double a = -0.5 * kPi + 2 * kPi * static_cast<double>(i) / static_cast<double>(count);
        s = {r * std::cos(a), r * std::sin(a), 0};
      } else {
        const double z = -1 + (2 * static_cast<double>(i) + 1) / static_cast<double>(count);
        const double rho = std::sqrt(std::max(0.0, 1 - z * z)), a = golden * static_cast<double>(i);
        s = {r * rho * std::cos(a), r * rho * std::sin(a), r * z};
      }
      keep_site(shape, dim, dx, R, origin, s, out);
    }
  }
  return out;
}

}  // namespace

double cos_degrees(double degrees) {
  const double r = std::fmod(degrees, 360.0);
  const double a = r < 0 ? r + 360.0 : r;
  if (a == 0) return 1;
  if (a == 90 || a == 270) return 0;
  if (a == 180) return -1;
  return std::cos(a * kPi / 180.0);
}

double sin_degrees(double degrees) {
  const double r = std::fmod(degrees, 360.0);
  const double a = r < 0 ? r + 360.0 : r;
  if (a == 0 || a == 180) return 0;
  if (a == 90) return 1;
  if (a == 270) return -1;
  return std::sin(a * kPi / 180.0);
}

Rotation rotation_2d(double degrees) {
  const double c = cos_degrees(degrees), s = sin_degrees(degrees);
  return Rotation{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

Rotation rotation_axis_angle(const Vec3& axis, double degrees) {
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  if (!(n > 0) || !std::isfinite(n)) throw std::invalid_argument("rotation axis must be a non-zero, finite vector");
  const Vec3 k{axis[0] / n, axis[1] / n, axis[2] / n};
  const double c = cos_degrees(degrees), s = sin_degrees(degrees), t = 1 - c;
  return Rotation{{{c + t * k[0] * k[0], t * k[0] * k[1] - s * k[2], t * k[0] * k[2] + s * k[1]},
               {t * k[1] * k[0] + s * k[2], c + t * k[1] * k[1], t * k[1] * k[2] - s * k[0]},
               {t * k[2] * k[0] - s * k[1], t * k[2] * k[1] + s * k[0], c + t * k[2] * k[2]}}};
}

Rotation rotation_xyz(double ax, double ay, double az) {
  const double cx = cos_degrees(ax), sx = sin_degrees(ax);
  const double cy = cos_degrees(ay), sy = sin_degrees(ay);
  const double cz = cos_degrees(az), sz = sin_degrees(az);
  const Rotation rx{{{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}}};
  const Rotation ry{{{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}}};
  const Rotation rz{{{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}}};
  return multiply(rz, multiply(ry, rx));
}

bool is_identity(const Rotation& r) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (r[i][j] != (i == j ? 1.0 : 0.0)) return false;
  return true;
}

const char* lattice_kind_name(LatticeKind kind, int dim) {
  switch (kind) {
    case LatticeKind::Cubic: return dim == 2 ? "square" : "cubic";
    case LatticeKind::Hexagonal: return "hexagonal";
    case LatticeKind::Fcc: return "fcc";
    case LatticeKind::Hcp: return "hcp";
    case LatticeKind::Shells: return "shells";
  }
  return "cubic";
}

bool lattice_kind_allowed(LatticeKind kind, int dim) {
  switch (kind) {
    case LatticeKind::Cubic: return dim >= 1 && dim <= 3;
    case LatticeKind::Hexagonal: return dim == 2;
    case LatticeKind::Fcc:
    case LatticeKind::Hcp: return dim == 3;
    case LatticeKind::Shells: return dim == 2 || dim == 3;
  }
  return false;
}

double lattice_site_volume(LatticeKind kind, int dim, double dx) {
  const Geometry g = geometry(kind, dx);
  if (dim == 1) return dx;
  if (dim == 2) return g.cx * g.cy;
  return g.cx * g.cy * g.cz;
}

double lattice_equivalent_spacing(LatticeKind kind, int dim, double dx) {
  if (kind == LatticeKind::Cubic) return dx;
  return std::pow(lattice_site_volume(kind, dim, dx), 1.0 / dim);
}

std::vector<Vec3> lattice_fill(const Shape& shape, int dim, const LatticeSpec& lattice, const Vec3& origin) {
  if (!lattice_kind_allowed(lattice.kind, dim))
    throw std::invalid_argument(std::string("lattice_fill: the ") + lattice_kind_name(lattice.kind, dim) +
                                " lattice does not exist in " + std::to_string(dim) + "-D");
  if (lattice.kind == LatticeKind::Cubic && !lattice.rotated) return lattice_fill(shape, dim, lattice.dx, origin);
  const double dx = lattice.dx;
  if (!(dx > 0) || !std::isfinite(dx))
    throw std::invalid_argument("lattice_fill: dx must be > 0 (got " + std::to_string(dx) + ")");
  if (dim == 1) throw std::invalid_argument("lattice_fill: a 1-D lattice cannot be rotated");
  for (int i = 0; i < dim; ++i)
    if (!std::isfinite(origin[i])) throw std::invalid_argument("lattice_fill: origin must be finite");
  const Rotation& R = lattice.rotation;
  if (dim == 2 && (R[0][2] != 0 || R[1][2] != 0 || R[2][0] != 0 || R[2][1] != 0))
    throw std::invalid_argument("lattice_fill: a 2-D rotation must stay in the x-y plane");
  if (lattice.kind == LatticeKind::Shells) return shell_fill(shape, dim, dx, R, origin);

  // The shape's bounds in the lattice frame: R^T (corner - origin) over the corners.
  const Bounds b = shape.bounds();
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  for (int d = 0; d < dim; ++d) {
    if (!std::isfinite(b.lo[d]) || !std::isfinite(b.hi[d]) || !(b.hi[d] > b.lo[d]))
      throw std::invalid_argument("lattice_fill: the shape has no finite extent in every used coordinate");
    lo[d] = std::numeric_limits<double>::infinity();
    hi[d] = -std::numeric_limits<double>::infinity();
  }
  for (int corner = 0; corner < (1 << dim); ++corner) {
    Vec3 w{0, 0, 0};
    for (int d = 0; d < dim; ++d) w[d] = ((corner >> d) & 1 ? b.hi[d] : b.lo[d]) - origin[d];
    for (int a = 0; a < dim; ++a) {
      double q = 0;
      for (int d = 0; d < dim; ++d) q += R[d][a] * w[d];
      lo[a] = std::min(lo[a], q);
      hi[a] = std::max(hi[a], q);
    }
  }
  const Geometry g = geometry(lattice.kind, dx);
  const double c[3] = {g.cx, g.cy, g.cz};
  long k_lo[3] = {0, 0, 0}, k_hi[3] = {0, 0, 0};
  double sites = 1;
  for (int a = 0; a < dim; ++a) {  // offsets lie in [0, 1.5): two sites of margin each side
    k_lo[a] = static_cast<long>(std::floor(lo[a] / c[a])) - 2;
    k_hi[a] = static_cast<long>(std::ceil(hi[a] / c[a])) + 2;
    sites *= static_cast<double>(k_hi[a] - k_lo[a] + 1);
    if (sites > kMaxSites)
      throw std::invalid_argument("lattice_fill: dx = " + std::to_string(dx) +
                                  " gives more than 4e9 lattice sites over the shape's bounds (check dx)");
  }

  std::vector<Vec3> out;
  Vec3 s{0, 0, 0};
  for (long l = k_lo[2]; l <= k_hi[2]; ++l) {
    s[2] = dim > 2 ? (static_cast<double>(l) + 0.5) * g.cz : 0.0;
    for (long j = k_lo[1]; j <= k_hi[1]; ++j) {
      s[1] = (static_cast<double>(j) + g.fy(l)) * g.cy;
      const double fx = g.fx(j, l);
      for (long i = k_lo[0]; i <= k_hi[0]; ++i) {
        s[0] = (static_cast<double>(i) + fx) * g.cx;
        keep_site(shape, dim, dx, R, origin, s, out);
      }
    }
  }
  return out;
}

}  // namespace sphlua
