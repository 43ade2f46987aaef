// Cell-linked-list pair search against a brute-force O(N^2) search:
// random points, smoothing length varying per particle, in 1, 2 and 3-D,
// through the dense cell table and (with far outliers) the sparse hash path.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "kernels/cubic_spline.hpp"
#include "neighbors/pair_list.hpp"

using namespace sphlua;

namespace {

template <int D>
using VecOf = typename Dim<D>::Vec;

struct Ref {
  double W, F;
};

// Brute force: every i < j with r_ij < 2 h_ij, h_ij = (h_i + h_j)/2, and
// i < owned (entries from `owned` on are ghosts: no ghost-ghost pairs).
template <int D>
std::map<std::pair<int, int>, Ref> brute_force(const std::vector<VecOf<D>>& x, const std::vector<double>& h,
                                               std::size_t owned) {
  using K = CubicSpline<D>;
  std::map<std::pair<int, int>, Ref> out;
  const int n = static_cast<int>(x.size());
  for (int i = 0; i < static_cast<int>(owned); ++i)
    for (int j = i + 1; j < n; ++j) {
      const double r = (x[i] - x[j]).norm();
      const double hij = 0.5 * (h[i] + h[j]);
      if (r >= K::support * hij) continue;
      out[{i, j}] = {K::W(r, hij), r > 0 ? K::dWdr(r, hij) / r : 0.0};
    }
  return out;
}

template <int D>
void compare(const std::vector<VecOf<D>>& x, const std::vector<double>& h, std::size_t owned) {
  PairList<D> list;
  list.template build<CubicSpline<D>>(x, h, owned);
  const std::vector<Pair<D>> pairs = list.all();
  const auto ref = brute_force<D>(x, h, owned);
  INFO("D = " << D << ", N = " << x.size() << " (" << owned << " owned): " << pairs.size() << " pairs from the cell list, "
       << ref.size() << " by brute force");
  REQUIRE(!ref.empty());
  CHECK(pairs.size() == ref.size());
  std::map<std::pair<int, int>, int> seen;
  long bad_value = 0, bad_order = 0, missing = 0, bad_xij = 0;
  for (const auto& p : pairs) {
    if (!(p.i < p.j)) ++bad_order;
    ++seen[{p.i, p.j}];
    auto it = ref.find({p.i, p.j});
    if (it == ref.end()) { ++missing; continue; }
    const double wscale = CubicSpline<D>::W(0.0, 0.5 * (h[p.i] + h[p.j]));
    if (std::abs(p.W - it->second.W) > 1e-13 * wscale) ++bad_value;
    // F against its natural scale W(0)/h^2 too: near the support edge F -> 0,
    // and 1 - q/2 there takes the rounding of q with a large relative weight
    const double hij = 0.5 * (h[p.i] + h[p.j]);
    const double fscale = wscale / (hij * hij);
    if (std::abs(p.F - it->second.F) > 1e-13 * (std::abs(it->second.F) + fscale)) ++bad_value;
    if ((p.xij - (x[p.i] - x[p.j])).norm() > 0) ++bad_xij;
  }
  long dup = 0;
  for (const auto& [k, c] : seen) if (c > 1) ++dup;
  CHECK(bad_order == 0);
  CHECK(missing == 0);   // pairs the cell list found that brute force does not
  CHECK(dup == 0);
  CHECK(seen.size() == ref.size());  // with the above: the same set of pairs
  CHECK(bad_value == 0);
  CHECK(bad_xij == 0);
}

template <int D>
void random_cloud(std::mt19937& rng, int n, double hlo, double hhi, std::vector<VecOf<D>>& x, std::vector<double>& h) {
  std::uniform_real_distribution<double> ux(0.0, 1.0), uh(hlo, hhi);
  for (int k = 0; k < n; ++k) {
    VecOf<D> p;
    for (int d = 0; d < D; ++d) p[d] = ux(rng);
    x.push_back(p);
    h.push_back(uh(rng));
  }
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("pairs: cell list equals brute force on random points with varying h", "[pairs]",
                       ((int D), D), 1, 2, 3) {
  std::mt19937 rng(12345 + D);
  const int n = D == 1 ? 300 : D == 2 ? 600 : 1200;
  const double hlo = D == 1 ? 0.004 : D == 2 ? 0.01 : 0.03;
  std::vector<VecOf<D>> x;
  std::vector<double> h;
  random_cloud<D>(rng, n, hlo, 3 * hlo, x, h);
  // a coincident pair (r = 0, F = 0) and points on the bounding box faces
  x.push_back(x[7]);
  h.push_back(h[7]);
  VecOf<D> corner = VecOf<D>::Zero(), far = VecOf<D>::Ones();
  x.push_back(corner); h.push_back(hlo);
  x.push_back(far); h.push_back(3 * hlo);
  compare<D>(x, h, x.size());
  // the last third as ghosts: the pairs among them go, the rest stay
  compare<D>(x, h, 2 * x.size() / 3);
}

TEMPLATE_TEST_CASE_SIG("pairs: a far outlier (sparse cell path) changes nothing", "[pairs]", ((int D), D), 1, 2, 3) {
  std::mt19937 rng(777 + D);
  const int n = D == 1 ? 200 : D == 2 ? 400 : 800;
  const double hlo = D == 1 ? 0.005 : D == 2 ? 0.015 : 0.04;
  std::vector<VecOf<D>> x;
  std::vector<double> h;
  random_cloud<D>(rng, n, hlo, 2 * hlo, x, h);
  // Outliers 1e4 away: the grid has (1e4 / (2 hmax))^D cells, far more than
  // 8 N + 1024, so the build takes the hash-map path. Two of them close to
  // each other, so that pairs are found in the far cells too: the three
  // are mutual neighbours (r = 1.5, 1.2, 2.7 hlo against reach 2, 3, 3 hlo).
  VecOf<D> o = VecOf<D>::Constant(1e4);
  x.push_back(o); h.push_back(hlo);
  o[0] += 1.5 * hlo; x.push_back(o); h.push_back(hlo);
  o[0] += 1.2 * hlo; x.push_back(o); h.push_back(2 * hlo);
  const double cells_x = 1e4 / (2 * 2 * hlo);
  REQUIRE(std::pow(cells_x, D) > 8.0 * x.size() + 1024);
  compare<D>(x, h, x.size());
  // the far pairs exist
  PairList<D> list;
  list.template build<CubicSpline<D>>(x, h, x.size());
  int far_pairs = 0;
  for (const auto& p : list.all()) if (p.i >= n && p.j >= n) ++far_pairs;
  CHECK(far_pairs == 3);
}

TEST_CASE("pairs: 3-D outlier far away (a cell count that overflows a long)", "[pairs]") {
  // 200 points in a 1 cm cube with h = 1 mm, and two neighbours 1e4 m away on
  // every axis: the grid is (1e4 / 2 mm)^3 = 1.25e20 cells, more than
  // LONG_MAX = 9.2e18, so ncell[0] * ncell[1] * ncell[2] (and the cell keys)
  // overflow. The sparse path exists for exactly this kind of scene (a
  // fragment that has flown off), and must give the brute-force pairs. It
  // once threw std::length_error from the wrapped (negative) total.
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> u(0.0, 0.01);
  std::vector<VecOf<3>> x;
  std::vector<double> h;
  for (int k = 0; k < 200; ++k) { x.push_back(VecOf<3>(u(rng), u(rng), u(rng))); h.push_back(1e-3); }
  x.push_back(VecOf<3>(1e4, 1e4, 1e4)); h.push_back(1e-3);
  x.push_back(VecOf<3>(1e4 + 1e-3, 1e4, 1e4)); h.push_back(1e-3);
  compare<3>(x, h, x.size());
}
