// Rotated and close-packed lattices (geometry/lattice.hpp): the default is
// today's fill bit for bit, a quarter turn maps the cubic lattice onto itself,
// every kind has nearest neighbours dx apart and the neighbour count of its
// packing, and a rotated body's sites times the site volume measure the shape.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "geometry/lattice.hpp"
#include "geometry/shape.hpp"

using namespace sphlua;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Vec3> sorted(std::vector<Vec3> v) {
  std::sort(v.begin(), v.end());
  return v;
}

LatticeSpec spec(LatticeKind kind, double dx, const Rotation& r) {
  LatticeSpec s;
  s.kind = kind;
  s.dx = dx;
  s.rotation = r;
  s.rotated = true;
  return s;
}

double dist(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Distance to the nearest other site, and how many sites lie at it (within 1e-9 dx), for site `i`.
std::pair<double, int> nearest(const std::vector<Vec3>& pts, std::size_t i, double dx) {
  double best = 1e300;
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (k != i) best = std::min(best, dist(pts[i], pts[k]));
  int count = 0;
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (k != i && std::abs(dist(pts[i], pts[k]) - best) < 1e-9 * dx) ++count;
  return {best, count};
}

// The site nearest to c.
std::size_t closest_to(const std::vector<Vec3>& pts, const Vec3& c) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < pts.size(); ++k)
    if (dist(pts[k], c) < dist(pts[best], c)) best = k;
  return best;
}

}  // namespace

TEST_CASE("the default lattice spec is today's axis-aligned fill, bit for bit", "[geometry][lattice]") {
  const auto rect = make_rectangle({-0.013, 0.002, 0}, {0.3, 0.2, 0});
  LatticeSpec s;
  s.dx = 0.0037;
  CHECK(lattice_fill(*rect, 2, s, Vec3{-0.013, 0.002, 0}) == lattice_fill(*rect, 2, 0.0037));
  const auto sph = make_sphere({0.1, -0.2, 0.3}, 0.05);
  s.dx = 0.004;
  CHECK(lattice_fill(*sph, 3, s, Vec3{0.01, 0.02, 0.03}) == lattice_fill(*sph, 3, 0.004, Vec3{0.01, 0.02, 0.03}));
}

TEST_CASE("a quarter turn maps the square and cubic lattices onto themselves, bitwise", "[geometry][lattice]") {
  const double dx = 0.01;
  const auto rect = make_rectangle({0, 0, 0}, {0.3, 0.2, 0});
  const auto ref = sorted(lattice_fill(*rect, 2, dx));
  for (double deg : {90.0, 180.0, 270.0, -90.0, 450.0, 0.0}) {
    INFO(deg);
    CHECK(sorted(lattice_fill(*rect, 2, spec(LatticeKind::Cubic, dx, rotation_2d(deg)), Vec3{0, 0, 0})) == ref);
  }
  const auto box = make_box({0, 0, 0}, {0.08, 0.05, 0.06});
  const auto ref3 = sorted(lattice_fill(*box, 3, dx));
  for (const Rotation& r : {rotation_axis_angle({0, 0, 1}, 90), rotation_axis_angle({1, 0, 0}, -90),
                        rotation_axis_angle({0, 2, 0}, 180), rotation_xyz(90, 90, 0), rotation_xyz(0, 270, 90)})
    CHECK(sorted(lattice_fill(*box, 3, spec(LatticeKind::Cubic, dx, r), Vec3{0, 0, 0})) == ref3);
  // Not a symmetry of the square lattice: 30 degrees gives other sites.
  CHECK(sorted(lattice_fill(*rect, 2, spec(LatticeKind::Cubic, dx, rotation_2d(30)), Vec3{0, 0, 0})) != ref);
}

TEST_CASE("rotations are orthonormal and compose as documented", "[geometry][lattice]") {
  for (const Rotation& r : {rotation_2d(33), rotation_axis_angle({1, 2, 3}, 71), rotation_xyz(10, 20, 30)})
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double s = 0;
        for (int k = 0; k < 3; ++k) s += r[k][i] * r[k][j];
        CHECK(s == Approx(i == j ? 1.0 : 0.0).margin(1e-15));
      }
  // x by 90 then z by 90 takes the y axis to z, then stays; x to y.
  const Rotation r = rotation_xyz(90, 0, 90);
  CHECK(r[0][1] == 0.0);
  CHECK(r[1][1] == 0.0);
  CHECK(r[2][1] == 1.0);
  CHECK(r[1][0] == 1.0);
  CHECK(is_identity(rotation_2d(360)));
  CHECK_FALSE(is_identity(rotation_2d(1e-3)));
}

TEST_CASE("every kind: nearest neighbours dx apart, as many as its packing has", "[geometry][lattice]") {
  const double dx = 0.01;
  struct Case {
    LatticeKind kind;
    int dim;
    int neighbours;
    double volume;  // site volume in units of dx^dim
  };
  for (const Case c : {Case{LatticeKind::Cubic, 2, 4, 1.0}, Case{LatticeKind::Hexagonal, 2, 6, std::sqrt(3.0) / 2},
                       Case{LatticeKind::Cubic, 3, 6, 1.0}, Case{LatticeKind::Fcc, 3, 12, 1 / std::sqrt(2.0)},
                       Case{LatticeKind::Hcp, 3, 12, 1 / std::sqrt(2.0)}}) {
    INFO(lattice_kind_name(c.kind, c.dim));
    CHECK(lattice_site_volume(c.kind, c.dim, dx) == Approx(c.volume * std::pow(dx, c.dim)).epsilon(1e-14));
    CHECK(lattice_equivalent_spacing(c.kind, c.dim, dx) == Approx(std::pow(c.volume, 1.0 / c.dim) * dx).epsilon(1e-14));
    for (double deg : {0.0, 17.0, 45.0}) {
      INFO(deg);
      const Rotation r = c.dim == 2 ? rotation_2d(deg) : rotation_axis_angle({1, -2, 0.5}, deg);
      const auto shape = c.dim == 2 ? make_disc({0, 0, 0}, 0.05) : make_sphere({0, 0, 0}, 0.04);
      const auto pts = lattice_fill(*shape, c.dim, spec(c.kind, dx, r), Vec3{0.001, 0.002, 0.003});
      const auto [d, n] = nearest(pts, closest_to(pts, {0, 0, 0}), dx);
      CHECK(d == Approx(dx).epsilon(1e-12));
      CHECK(n == c.neighbours);
    }
  }
  CHECK(lattice_equivalent_spacing(LatticeKind::Cubic, 2, 0.37) == 0.37);  // exactly dx: h unchanged bitwise
}

TEST_CASE("rotated bodies: sites x site volume measure the shape, no site outside it", "[geometry][lattice]") {
  const double dx = 0.002;
  const Vec3 lo{-0.1, 0.03, 0}, hi{0.2, 0.23, 0};
  const double area = 0.3 * 0.2, perimeter = 2 * (0.3 + 0.2);
  const auto rect = make_rectangle(lo, hi);
  for (LatticeKind kind : {LatticeKind::Cubic, LatticeKind::Hexagonal})
    for (double deg : {0.0, 10.0, 30.0, 45.0, 60.0, 90.0}) {
      INFO(lattice_kind_name(kind, 2) << " " << deg);
      const auto pts = lattice_fill(*rect, 2, spec(kind, dx, rotation_2d(deg)), lo);
      const double measured = static_cast<double>(pts.size()) * lattice_site_volume(kind, 2, dx);
      // A boundary layer of half a spacing along the perimeter bounds the count's error.
      CHECK(std::abs(measured - area) < 0.5 * perimeter * dx);
      CHECK(std::abs(measured / area - 1) < 0.01);
      for (const auto& p : pts) {
        // (a site on a face up to round-off counts as inside, as in the axis-aligned fill)
        CHECK(p[0] >= lo[0] - 1e-9 * dx);
        CHECK(p[0] <= hi[0] + 1e-9 * dx);
        CHECK(p[1] >= lo[1] - 1e-9 * dx);
        CHECK(p[1] <= hi[1] + 1e-9 * dx);
        CHECK(p[2] == 0.0);
      }
    }
  const double dx3 = 0.004;
  const Vec3 blo{0, 0, 0}, bhi{0.1, 0.08, 0.06};
  const double volume = 0.1 * 0.08 * 0.06, surface = 2 * (0.1 * 0.08 + 0.1 * 0.06 + 0.08 * 0.06);
  const auto box = make_box(blo, bhi);
  for (LatticeKind kind : {LatticeKind::Cubic, LatticeKind::Fcc, LatticeKind::Hcp})
    for (const Rotation& r : {rotation_axis_angle({0, 0, 1}, 0), rotation_axis_angle({1, 1, 1}, 30), rotation_xyz(20, 35, 50)}) {
      INFO(lattice_kind_name(kind, 3));
      const auto pts = lattice_fill(*box, 3, spec(kind, dx3, r), blo);
      const double measured = static_cast<double>(pts.size()) * lattice_site_volume(kind, 3, dx3);
      CHECK(std::abs(measured - volume) < 0.5 * surface * dx3);
      CHECK(std::abs(measured / volume - 1) < 0.035);  // fcc unrotated: -3.0 % (21.2 layers fit)
      for (const auto& p : pts)
        for (int d = 0; d < 3; ++d) {
          CHECK(p[d] >= blo[d] - 1e-9 * dx3);
          CHECK(p[d] <= bhi[d] + 1e-9 * dx3);
        }
    }
  // A disc on the hexagonal lattice, a sphere on fcc.
  const auto disc = lattice_fill(*make_disc({0, 0, 0}, 0.1), 2, spec(LatticeKind::Hexagonal, dx, rotation_2d(12)), {0, 0, 0});
  CHECK(static_cast<double>(disc.size()) * lattice_site_volume(LatticeKind::Hexagonal, 2, dx) ==
        Approx(kPi * 0.01).epsilon(0.01));
  const auto ball = lattice_fill(*make_sphere({0, 0, 0}, 0.03), 3, spec(LatticeKind::Fcc, dx3, rotation_xyz(0, 0, 0)), {0, 0, 0});
  CHECK(static_cast<double>(ball.size()) * lattice_site_volume(LatticeKind::Fcc, 3, dx3) ==
        Approx(4.0 / 3.0 * kPi * 0.03 * 0.03 * 0.03).epsilon(0.03));
}

TEST_CASE("two rotated bodies touching along a face share no site", "[geometry][lattice]") {
  const double dx = 0.003;
  const LatticeSpec s = spec(LatticeKind::Hexagonal, dx, rotation_2d(23));
  const Vec3 origin{0.0011, -0.0007, 0};
  auto a = lattice_fill(*make_rectangle({0, 0, 0}, {0.1, 0.05, 0}), 2, s, origin);
  auto b = lattice_fill(*make_rectangle({0.1, 0, 0}, {0.2, 0.05, 0}), 2, s, origin);
  auto whole = lattice_fill(*make_rectangle({0, 0, 0}, {0.2, 0.05, 0}), 2, s, origin);
  std::set<Vec3> all(a.begin(), a.end());
  all.insert(b.begin(), b.end());
  CHECK(all.size() == a.size() + b.size());
  CHECK(all.size() == whole.size());
}

TEST_CASE("lattice kinds the dimension lacks are refused", "[geometry][lattice]") {
  const auto rect = make_rectangle({0, 0, 0}, {0.1, 0.1, 0});
  CHECK_THROWS_WITH(lattice_fill(*rect, 2, spec(LatticeKind::Fcc, 0.01, rotation_2d(0)), {0, 0, 0}),
                    Catch::Contains("the fcc lattice does not exist in 2-D"));
  CHECK_THROWS_WITH(lattice_fill(*make_box({0, 0, 0}, {1, 1, 1}), 3, spec(LatticeKind::Hexagonal, 0.1, rotation_2d(0)), {0, 0, 0}),
                    Catch::Contains("the hexagonal lattice does not exist in 3-D"));
  CHECK_THROWS_WITH(rotation_axis_angle({0, 0, 0}, 10), Catch::Contains("non-zero"));
}
