// The row loops of the hot passes (parallel/pair_loop.hpp: i's sums held
// along its row, the geometry from raw pointers) against the per-pair loop
// they replace: the same pairs, each once, and bitwise the same sums, on
// points with far pairs (two bodies, ghosts), pairs of equal and of
// different h, on 1 and 2 threads.
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "kernels/cubic_spline.hpp"
#include "kernels/wendland_c2.hpp"
#include "parallel/pair_loop.hpp"
#include "parallel/threads.hpp"

using namespace sphlua;

namespace {

using Vec = Dim<2>::Vec;

// A jittered lattice (neighbours close in index, as the engine's fill makes
// them: near pairs in blocks), two bodies side by side, the last column ghosts.
struct Cloud {
  std::vector<Vec> x;
  std::vector<double> h;
  std::vector<int> body;
  std::size_t owned = 0;
};

Cloud cloud() {
  Cloud c;
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> jit(-0.2, 0.2), uh(1.1, 1.5);
  const int nx = 40, ny = 30;
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b) {
      c.x.push_back(Vec(a + jit(rng), b + jit(rng)));
      const double hr = uh(rng);
      c.h.push_back(a < nx / 2 ? 1.3 : hr);  // one h on body 0 (KernelGeometry's 1/h_i), varying on body 1
      c.body.push_back(a < nx / 2 ? 0 : 1);
    }
  c.owned = c.x.size() - ny;
  return c;
}

// Sums of the shape a pass takes: a scalar and a vector per particle, added
// to i and subtracted from j, of the pair's W, F and x_ij.
struct Sums {
  std::vector<double> s;
  std::vector<Vec> v;
};

Vec term(const Pair<2>& pr, const std::vector<double>& h) {
  return (pr.F * h[pr.j]) * pr.xij + pr.W * Vec(1.0, -2.0);
}

struct Row {
  const std::vector<double>* h;
  double* s;
  Vec* v;
  long* visits;  // per slot
  struct Acc {
    double s;
    Vec v;
  };
  Acc begin(std::size_t i) const { return {s[i], v[i]}; }
  void end(std::size_t i, const Acc& acc) const { s[i] = acc.s; v[i] = acc.v; }
  void pair(Acc& acc, std::size_t k, const Pair<2>& pr) const {
    ++visits[k];
    const Vec t = term(pr, *h);
    acc.s += pr.W * pr.xij.squaredNorm();
    s[pr.j] -= pr.W * pr.xij.squaredNorm();
    acc.v += t;
    v[pr.j] -= t;
  }
};

template <class K>
void check_rows(int threads) {
  const Cloud c = cloud();
  PairList<2> pl;
  pl.skin = 0.1;
  pl.update<K>(c.x, c.h, &c.body, c.owned, true);
  REQUIRE(pl.far_pairs() > 0);
  REQUIRE(pl.blocks() > 2);
  set_threads(threads);
  const std::size_t n = c.x.size();
  Sums ref{std::vector<double>(n, 0.0), std::vector<Vec>(n, Vec::Zero())};
  for_each_pair(pl, [&](std::size_t, const Pair<2>& pr) {
    const Vec t = term(pr, c.h);
    ref.s[pr.i] += pr.W * pr.xij.squaredNorm();
    ref.s[pr.j] -= pr.W * pr.xij.squaredNorm();
    ref.v[pr.i] += t;
    ref.v[pr.j] -= t;
  });
  // the kernel's geometry
  Sums got{std::vector<double>(n, 0.0), std::vector<Vec>(n, Vec::Zero())};
  std::vector<long> visits(pl.slots(), 0);
  std::vector<double> ih;
  for_each_row_with(pl, KernelGeometry<2>{c.x.data(), c.h.data(), inverse_h(c.h, ih), pl.wendland()},
                    Row{&c.h, got.s.data(), got.v.data(), visits.data()});
  CHECK(got.s == ref.s);
  CHECK(got.v == ref.v);
  // the stored geometry
  PairStore<2> st;
  ensure_geometry(pl, st);
  Sums stored{std::vector<double>(n, 0.0), std::vector<Vec>(n, Vec::Zero())};
  for_each_row_with(pl, StoredGeometry<2>{c.x.data(), st.W.data(), st.F.data()},
                    Row{&c.h, stored.s.data(), stored.v.data(), visits.data()});
  CHECK(stored.s == ref.s);
  CHECK(stored.v == ref.v);
  // every pair twice (once per loop), no empty slot visited
  long pairs = 0, bad = 0;
  pl.for_each([&](std::size_t k, const Pair<2>&) { ++pairs; if (visits[k] != 2) ++bad; });
  long total = 0;
  for (long v : visits) total += v;
  CHECK(bad == 0);
  CHECK(total == 2 * pairs);
  CHECK(static_cast<std::size_t>(pairs) == pl.size());
  set_threads(1);
}

}  // namespace

TEST_CASE("pair rows: the row loop gives bitwise the per-pair loop's sums, every pair once", "[pairs]") {
  for (const int t : {1, 2}) {
    INFO("threads " << t);
    check_rows<CubicSpline<2>>(t);
    check_rows<WendlandC2<2>>(t);
  }
}
