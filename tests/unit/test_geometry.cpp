// Shapes and lattice fill: counts, areas/volumes, boundary conventions, input checks.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <stdexcept>

#include "geometry/shape.hpp"

using namespace sphlua;

namespace {

constexpr double kPi = 3.14159265358979323846;

bool all_distinct(const std::vector<Vec3>& pts) {
  std::set<Vec3> s(pts.begin(), pts.end());
  return s.size() == pts.size();
}

}  // namespace

TEST_CASE("segment gives exactly n increasing cell-centred points", "[geometry]") {
  const double dx = 0.1 / 200;
  auto pts = lattice_fill(*make_segment(0.0, 0.1), 1, dx);
  REQUIRE(pts.size() == 200);
  CHECK(pts.front()[0] == Approx(dx / 2));
  CHECK(pts.back()[0] == Approx(0.1 - dx / 2));
  for (size_t i = 1; i < pts.size(); ++i) {
    CHECK(pts[i][0] > pts[i - 1][0]);
    CHECK(pts[i][1] == 0.0);
    CHECK(pts[i][2] == 0.0);
  }
  // Awkward spacings that are not exactly representable.
  for (int n : {3, 7, 10, 49, 333, 1000}) {
    CHECK(lattice_fill(*make_segment(-0.3, 0.7), 1, 1.0 / n, Vec3{-0.3, 0, 0}).size() == static_cast<size_t>(n));
  }
}

TEST_CASE("rectangle and box counts, x fastest", "[geometry]") {
  auto r = lattice_fill(*make_rectangle({0, 0, 0}, {0.3, 0.2, 0}), 2, 0.01);
  REQUIRE(r.size() == 30 * 20);
  CHECK(r[1][0] > r[0][0]);
  CHECK(r[1][1] == r[0][1]);
  CHECK(r[30][1] > r[0][1]);
  CHECK(all_distinct(r));

  auto b = lattice_fill(*make_box({-1, -1, -1}, {1, 0.5, 0}), 3, 0.1);
  CHECK(b.size() == 20 * 15 * 10);
  CHECK(all_distinct(b));
}

TEST_CASE("disc, ring, sphere, cylinder measure", "[geometry]") {
  const double dx = 0.01;
  const double R = 1.0;
  auto d = lattice_fill(*make_disc({0.3, -0.2, 0}, R), 2, dx);
  CHECK(d.size() * dx * dx == Approx(kPi * R * R).epsilon(0.02));

  auto ring = lattice_fill(*make_ring({0, 0, 0}, 0.5, 1.0), 2, dx);
  CHECK(ring.size() * dx * dx == Approx(kPi * (1.0 - 0.25)).epsilon(0.02));

  const double dx3 = 0.04;
  auto s = lattice_fill(*make_sphere({0, 0, 0}, 1.0), 3, dx3);
  CHECK(s.size() * dx3 * dx3 * dx3 == Approx(4.0 / 3.0 * kPi).epsilon(0.03));

  // Tilted cylinder: volume pi r^2 L, and every point within radius/length.
  const Vec3 axis{1, 1, 0};  // not normalised on purpose
  auto cyl = make_cylinder({0, 0, 0}, axis, 0.3, 2.0);
  auto c = lattice_fill(*cyl, 3, dx3);
  CHECK(c.size() * dx3 * dx3 * dx3 == Approx(kPi * 0.09 * 2.0).epsilon(0.03));
  const double inv = 1 / std::sqrt(2.0);
  for (const auto& p : c) {
    const double along = (p[0] + p[1]) * inv;
    REQUIRE(along >= 0);
    REQUIRE(along < 2.0);
    REQUIRE(p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - along * along < 0.09);
  }
  const Bounds cb = cyl->bounds();
  CHECK(cb.lo[2] == Approx(-0.3));
  CHECK(cb.hi[0] == Approx(2.0 * inv + 0.3 * inv));
}

TEST_CASE("bounds of simple shapes", "[geometry]") {
  const Bounds d = make_disc({1, 2, 0}, 0.5)->bounds();
  CHECK(d.lo == Vec3{0.5, 1.5, 0});
  CHECK(d.hi == Vec3{1.5, 2.5, 0});
  const Bounds s = make_segment(-1, 2)->bounds();
  CHECK(s.lo == Vec3{-1, 0, 0});
  CHECK(s.hi == Vec3{2, 0, 0});
  const Bounds u = make_union({make_rectangle({0, 0, 0}, {1, 1, 0}), make_rectangle({2, -1, 0}, {3, 0.5, 0})})->bounds();
  CHECK(u.lo == Vec3{0, -1, 0});
  CHECK(u.hi == Vec3{3, 1, 0});
}

TEST_CASE("union of overlapping rectangles counts no point twice", "[geometry]") {
  auto a = make_rectangle({0, 0, 0}, {1, 1, 0});
  auto b = make_rectangle({0.5, 0.5, 0}, {1.5, 1.5, 0});
  auto u = lattice_fill(*make_union({a, b}), 2, 0.1, Vec3{0, 0, 0});
  // 100 + 100 - 25 overlap.
  CHECK(u.size() == 175);
  CHECK(all_distinct(u));
}

TEST_CASE("disc minus disc equals ring; disc and ring partition the plane", "[geometry]") {
  const double dx = 0.02;
  const Vec3 o{-1, -1, 0};
  auto ring = lattice_fill(*make_ring({0, 0, 0}, 0.4, 1.0), 2, dx, o);
  auto diff = lattice_fill(*make_difference(make_disc({0, 0, 0}, 1.0), make_disc({0, 0, 0}, 0.4)), 2, dx, o);
  CHECK(ring.size() == diff.size());
  CHECK(ring == diff);
  auto inner = lattice_fill(*make_disc({0, 0, 0}, 0.4), 2, dx, o);
  auto whole = lattice_fill(*make_disc({0, 0, 0}, 1.0), 2, dx, o);
  CHECK(inner.size() + ring.size() == whole.size());
  // Radius exactly on lattice sites along the axes (0.4 = 20 dx from a site
  // row through the centre): still a partition.
  const Vec3 o2{-1 - dx / 2, -1 - dx / 2, 0};
  CHECK(lattice_fill(*make_disc({0, 0, 0}, 0.4), 2, dx, o2).size() +
            lattice_fill(*make_ring({0, 0, 0}, 0.4, 1.0), 2, dx, o2).size() ==
        lattice_fill(*make_disc({0, 0, 0}, 1.0), 2, dx, o2).size());
}

TEST_CASE("predicate shape", "[geometry]") {
  Bounds box;
  box.lo = {0, 0, 0};
  box.hi = {1, 1, 0};
  // Lower-left triangle: half the unit square.
  auto tri = make_predicate(box, [](const Vec3& p) { return p[0] + p[1] < 1.0; });
  auto pts = lattice_fill(*tri, 2, 0.01);
  CHECK(pts.size() * 1e-4 == Approx(0.5).epsilon(0.02));
  for (const auto& p : pts) REQUIRE(p[0] + p[1] < 1.0);
  // The box clips a predicate that is true everywhere.
  auto all = make_predicate(box, [](const Vec3&) { return true; });
  CHECK(lattice_fill(*all, 2, 0.1).size() == 100);
}

TEST_CASE("touching segments interleave without duplicates", "[geometry]") {
  const double L = 0.05;
  const int n = 100;
  const double dx = L / n;
  auto left = lattice_fill(*make_segment(-L, 0), 1, dx);
  auto right = lattice_fill(*make_segment(0, L), 1, dx);
  REQUIRE(left.size() == n);
  REQUIRE(right.size() == n);
  std::vector<Vec3> all = left;
  all.insert(all.end(), right.begin(), right.end());
  double min_gap = 1e300;
  for (size_t i = 0; i < all.size(); ++i)
    for (size_t j = i + 1; j < all.size(); ++j) min_gap = std::min(min_gap, std::abs(all[i][0] - all[j][0]));
  CHECK(min_gap > dx / 2);
  CHECK(min_gap == Approx(dx));

  // Shared origin with sites exactly on the contact plane x = 0: each site is
  // claimed by exactly one of the two segments.
  const Vec3 o{-L - dx / 2, 0, 0};
  auto l2 = lattice_fill(*make_segment(-L, 0), 1, dx, o);
  auto r2 = lattice_fill(*make_segment(0, L), 1, dx, o);
  auto both = lattice_fill(*make_segment(-L, L), 1, dx, o);
  CHECK(l2.size() + r2.size() == both.size());
  std::vector<Vec3> joined = l2;
  joined.insert(joined.end(), r2.begin(), r2.end());
  CHECK(all_distinct(joined));
}

TEST_CASE("counts stay exact far from the coordinate origin", "[geometry]") {
  const double dx = 0.1 / 200;
  for (double x0 : {1.0, 37.3, 1000.0, -2.5e4}) {
    INFO("x0 = " << x0);
    CHECK(lattice_fill(*make_segment(x0, x0 + 0.1), 1, dx).size() == 200);
    // Sites exactly on both ends and on the contact point x0 + 0.05.
    const Vec3 o{x0 - dx / 2, 0, 0};
    const auto a = lattice_fill(*make_segment(x0, x0 + 0.05), 1, dx, o).size();
    const auto b = lattice_fill(*make_segment(x0 + 0.05, x0 + 0.1), 1, dx, o).size();
    CHECK(a + b == lattice_fill(*make_segment(x0, x0 + 0.1), 1, dx, o).size());
    CHECK(a + b == 200);
  }
}

TEST_CASE("touching boxes with a shared lattice partition it", "[geometry]") {
  const double dx = 0.1;
  const Vec3 o{0, 0, 0};
  auto a = lattice_fill(*make_box({0, 0, 0}, {0.3, 0.3, 0.3}), 3, dx, o);
  auto b = lattice_fill(*make_box({0.3, 0, 0}, {0.7, 0.3, 0.3}), 3, dx, o);
  CHECK(a.size() == 27);
  CHECK(b.size() == 36);
}

TEST_CASE("bad inputs throw invalid_argument naming the parameter", "[geometry]") {
  auto throws_with = [](auto&& f, const std::string& word) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(word) != std::string::npos);
      return;
    }
    FAIL("no std::invalid_argument for " << word);
  };
  auto seg = make_segment(0, 1);
  throws_with([&] { lattice_fill(*seg, 1, 0.0); }, "dx");
  throws_with([&] { lattice_fill(*seg, 1, -0.1); }, "dx");
  throws_with([&] { lattice_fill(*seg, 1, std::nan("")); }, "dx");
  throws_with([&] { lattice_fill(*seg, 0, 0.1); }, "dim");
  throws_with([&] { lattice_fill(*seg, 4, 0.1); }, "dim");
  throws_with([&] { lattice_fill(*seg, 2, 0.1); }, "dim");  // 1-D shape on a 2-D lattice
  throws_with([&] { lattice_fill(*seg, 1, 1e-12); }, "dx");  // absurd site count
  throws_with([] { make_segment(1, 1); }, "x1");
  throws_with([] { make_rectangle({0, 0, 0}, {1, 0, 0}); }, "hi");
  throws_with([] { make_box({0, 0, 0}, {1, 1, -1}); }, "hi");
  throws_with([] { make_disc({0, 0, 0}, 0); }, "radius");
  throws_with([] { make_sphere({0, 0, 0}, -1); }, "radius");
  throws_with([] { make_ring({0, 0, 0}, 1.0, 1.0); }, "r_inner");
  throws_with([] { make_ring({0, 0, 0}, 2.0, 1.0); }, "r_inner");
  throws_with([] { make_ring({0, 0, 0}, -0.1, 1.0); }, "r_inner");
  throws_with([] { make_cylinder({0, 0, 0}, {0, 0, 0}, 1, 1); }, "axis");
  throws_with([] { make_cylinder({0, 0, 0}, {0, 0, 1}, 0, 1); }, "radius");
  throws_with([] { make_cylinder({0, 0, 0}, {0, 0, 1}, 1, 0); }, "length");
  throws_with([] { make_union({}); }, "parts");
  throws_with([] { make_union({nullptr}); }, "parts");
  throws_with([] { make_difference(nullptr, make_segment(0, 1)); }, "a");
  throws_with([] { make_predicate(Bounds{}, [](const Vec3&) { return true; }); }, "box");
  throws_with([] { make_predicate(Bounds{{0, 0, 0}, {1, 1, 0}}, nullptr); }, "inside");
}
