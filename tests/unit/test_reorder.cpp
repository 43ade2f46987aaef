// Space-filling-curve reordering (particles/reorder.hpp, api/engine_reorder.hpp)
// and the stable particle id. A scene built in a shuffled order and
// reordered at every step must give the run of the scene
// built in lattice order and never reordered, particle by particle (matched
// through id), to round-off: a field the reorder forgot to permute, an
// index-keyed state it forgot to remap (cut contact pairs, mirror-ghost
// sources) or a stale pair list shows as an O(1) difference.
#include <catch2/catch.hpp>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "api/simulation.hpp"
#include "geometry/shape.hpp"
#include "neighbors/pair_list.hpp"
#include "particles/reorder.hpp"
#include "test_support.hpp"

using namespace sphlua;
namespace fs = std::filesystem;
using sphlua::test::slurp;
using TempDir = sphlua::test::TempDir;

namespace {

// The checkpoint test's scene (test_support.hpp): strength, AV with a
// switch, the conservative correction, artificial stress, XSPH,
// compression-only contact and a mirror plane, each with state of its own
// that a reorder must carry along.
SceneSpec blocks(IntegratorKind integrator = IntegratorKind::Leapfrog) {
  SceneSpec s = sphlua::test::colliding_blocks(integrator);
  // a short skin: the list is rebuilt every few steps, so the run reorders often
  s.neighbour_skin = 0.05;
  return s;
}

// The scene with each body's particles in a shuffled order, and for each
// particle of the shuffled build the build index it has in `s`.
SceneSpec shuffled(SceneSpec s, std::vector<long>& lattice_index) {
  lattice_index.clear();
  long first = 0;
  for (std::size_t b = 0; b < s.bodies.size(); ++b) {
    auto& body = s.bodies[b];
    const auto order = shuffled_order(body.x.size(), 1234 + b);
    std::vector<Vec3> x(body.x.size()), v(body.x.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      x[k] = body.x[order[k]];
      v[k] = body.v[order[k]];
      lattice_index.push_back(first + static_cast<long>(order[k]));
    }
    body.x = std::move(x);
    body.v = std::move(v);
    first += static_cast<long>(order.size());
  }
  return s;
}

struct State {
  std::vector<double> id, x, y, vx, vy, rho, e, sxy, eps_p;
};
State state_of(Simulation& sim) {
  auto& s = sim.state();
  return {s.values("id"), s.values("x"), s.values("y"), s.values("vx"), s.values("vy"), s.values("rho"),
          s.values("e"), s.values("s_xy"), s.values("eps_p")};
}

// Largest |a - b| over particles matched by id through `map` (b's id -> a's id).
double max_diff(const std::vector<double>& a, const std::vector<double>& a_id, const std::vector<double>& b,
                const std::vector<double>& b_id, const std::vector<long>& map) {
  std::vector<std::size_t> row_of(a.size());
  for (std::size_t r = 0; r < a.size(); ++r) row_of[static_cast<std::size_t>(a_id[r])] = r;
  double worst = 0;
  for (std::size_t r = 0; r < b.size(); ++r) {
    const std::size_t q = static_cast<std::size_t>(map[static_cast<std::size_t>(b_id[r])]);
    worst = std::max(worst, std::abs(a[row_of[q]] - b[r]));
  }
  return worst;
}

double spread(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}

bool is_permutation_of_build_order(const std::vector<double>& id) {
  std::vector<double> s = id;
  std::sort(s.begin(), s.end());
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s[k] != static_cast<double>(k)) return false;
  return true;
}

}  // namespace

TEST_CASE("reorder: a shuffled build reordered along the curve runs as the lattice build, particle by particle",
          "[reorder]") {
  for (const auto integrator : {IntegratorKind::Leapfrog, IntegratorKind::PredictorCorrector}) {
    INFO((integrator == IntegratorKind::Leapfrog ? "leapfrog" : "predictor-corrector"));
    const long steps = 120;  // contact from step ~10
    auto plain = Simulation::create(blocks(integrator));
    plain->advance(steps);
    const State a = state_of(*plain);

    std::vector<long> map;
    SceneSpec s = shuffled(blocks(integrator), map);
    s.reorder_every = 1;
    auto moved = Simulation::create(s);
    const std::vector<double> id_start = moved->state().values("id");
    moved->advance(steps);
    const State b = state_of(*moved);
    CHECK_THAT(moved->describe(), Catch::Contains("particle order: Morton curve"));

    // the storage order is neither the build order nor the one of the first
    // reorder: later reorders moved particles too
    REQUIRE(is_permutation_of_build_order(b.id));
    CHECK(b.id != id_start);
    std::vector<double> build(b.id.size());
    std::iota(build.begin(), build.end(), 0.0);
    CHECK(b.id != build);
    CHECK(!plain->state().cut_contact_pairs().empty());  // the contact cut pairs, which the reorder remaps

    // Round-off may grow through the impact; measured here: no difference at
    // all (1e-14 of the range on a 16 x 16 block, decks); S left unpermuted
    // gives 4e-4 in x and 1e-2 in v.
    const auto close = [&](const std::vector<double>& fa, const std::vector<double>& fb) {
      return max_diff(fa, a.id, fb, b.id, map) / spread(fa);
    };
    CHECK(close(a.x, b.x) < 1e-9);
    CHECK(close(a.y, b.y) < 1e-9);
    CHECK(close(a.vx, b.vx) < 1e-7);
    CHECK(close(a.vy, b.vy) < 1e-7);
    CHECK(close(a.rho, b.rho) < 1e-7);
    CHECK(close(a.e, b.e) < 1e-7);
    CHECK(close(a.sxy, b.sxy) < 1e-7);
    CHECK(close(a.eps_p, b.eps_p) < 1e-7);
    // conservation: totals agree to round-off
    const Vec3 pa = plain->state().momentum(-1), pb = moved->state().momentum(-1);
    CHECK(std::abs(pa[1] - pb[1]) < 1e-10 * std::abs(pa[1]));
    CHECK(std::abs(plain->state().total_energy(-1) - moved->state().total_energy(-1)) <
          1e-10 * plain->state().total_energy(-1));

    // the same run again: bitwise the same (fixed thread count)
    auto again = Simulation::create(s);
    again->advance(steps);
    const State c = state_of(*again);
    CHECK(c.id == b.id);
    CHECK(c.x == b.x);
    CHECK(c.vy == b.vy);
    CHECK(c.sxy == b.sxy);
  }
}

TEST_CASE("reorder: along the Morton curve neighbours are close in memory", "[reorder]") {
  // a 3-D block of 20^3 particles, in lattice order and stored in a random order
  const double dx = 1e-3;
  const std::vector<Vec3> lattice = lattice_fill(*make_box({0, 0, 0}, {0.02, 0.02, 0.02}), 3, dx);
  REQUIRE(lattice.size() == 8000);
  std::vector<Vec3> pts = lattice;
  shuffle_points(pts, 7);
  auto particles = [&](const std::vector<Vec3>& at) {
    Particles<3> P;
    P.allocate(at.size(), FieldSet{});
    for (std::size_t i = 0; i < at.size(); ++i) {
      P.x[i] = Dim<3>::Vec(at[i][0], at[i][1], at[i][2]);
      P.h[i] = 1.3 * dx;
      P.id[i] = static_cast<int>(i);
    }
    return P;
  };
  // mean |i - j| over the pairs, and the share of pairs within 64 indices
  auto distances = [](const Particles<3>& P) {
    PairList<3> pairs;
    pairs.build<CubicSpline<3>>(P.x, P.h, P.owned);
    long close = 0;
    pairs.for_each([&](std::size_t, const Pair<3>& pr) { close += std::abs(pr.j - pr.i) <= 64; });
    return std::pair<double, double>{mean_index_distance(pairs), double(close) / double(pairs.size())};
  };
  Particles<3> P = particles(pts);
  const auto [shuffled_mean, shuffled_close] = distances(P);
  const auto [lattice_mean, lattice_close] = distances(particles(lattice));

  const std::vector<int> order = morton_order<3>(P.x, {0, P.owned}, 1.3 * dx);
  const std::vector<int> inv = permute_owned(P, order);
  for (std::size_t i = 0; i < P.owned; ++i) {
    REQUIRE(inv[order[i]] == static_cast<int>(i));
    REQUIRE(P.x[i] == Dim<3>::Vec(pts[order[i]][0], pts[order[i]][1], pts[order[i]][2]));  // every field follows
    REQUIRE(P.id[i] == order[i]);
  }
  const auto [curve_mean, curve_close] = distances(P);
  INFO("mean |i - j|: shuffled " << shuffled_mean << ", lattice " << lattice_mean << ", Morton " << curve_mean
       << "; pairs within 64: shuffled " << shuffled_close << ", lattice " << lattice_close << ", Morton " << curve_close);
  CHECK(shuffled_mean > 2000);  // ~ n / 3 for random storage
  CHECK(curve_mean < shuffled_mean / 5);
  CHECK(shuffled_close < 0.05);
  CHECK(curve_close > 0.5);
  CHECK(curve_close > lattice_close);  // the lattice's z neighbours are 400 apart
  // a second reorder of unmoved particles changes nothing
  const std::vector<int> again = morton_order<3>(P.x, {0, P.owned}, 1.3 * dx);
  for (std::size_t i = 0; i < P.owned; ++i) REQUIRE(again[i] == static_cast<int>(i));
}

TEST_CASE("reorder: a restart across reorders continues bitwise, ids included", "[reorder]") {
  TempDir a, b;
  std::vector<long> map;
  auto scene = [&](const fs::path& dir) {
    SceneSpec s = shuffled(blocks(), map);
    s.reorder_every = 2;
    s.output.dir = dir.string();
    s.output.name = "busy";
    return s;
  };
  CheckpointPolicy p;
  p.every = 2e-8;  // every step
  p.keep = 1000;
  p.id = {"deckhash", "v0=300\n"};
  auto ckpt = [](const fs::path& dir, long step) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "busy_%09ld.ckpt", step);
    return dir / "checkpoints" / buf;
  };
  const long k = 50, m = 110;
  std::vector<double> id_k;
  {
    auto run = Simulation::create(scene(a.path));
    run->set_checkpoints(p);
    run->advance(k);
    id_k = run->state().values("id");
    run->advance(m - k);
    CHECK(run->state().values("id") != id_k);  // reorders between k and m
  }
  REQUIRE(fs::exists(ckpt(a.path, k)));
  sphlua::test::copy_snapshots(a.path, b.path, "busy");  // the output the checkpoint continues
  auto resumed = Simulation::create(scene(b.path));
  resumed->set_checkpoints(p);
  resumed->restore(ckpt(a.path, k).string(), p.id);
  CHECK(resumed->state().values("id") == id_k);
  resumed->advance(m - k);
  REQUIRE(fs::exists(ckpt(b.path, m)));
  CHECK(slurp(ckpt(b.path, m)) == slurp(ckpt(a.path, m)));
}

TEST_CASE("reorder: snapshots carry id, and x read through it is the lattice run's", "[reorder]") {
  TempDir dir;
  std::vector<long> map;
  SceneSpec s = shuffled(blocks(), map);
  s.reorder_every = 1;
  s.max_steps = 30;
  s.output.dir = dir.path.string();
  s.output.name = "ids";
  auto run = Simulation::create(s);
  run->run();
  auto plain = Simulation::create(blocks());
  plain->advance(30);
  const std::vector<double> a_id = plain->state().values("id"), a_x = plain->state().values("x");

  // the last snapshot: datasets id [n] and x [n, 2]
  const fs::path snap = dir.path / "ids_snapshots" / "000001.h5";
  REQUIRE(fs::exists(snap));
  hid_t f = H5Fopen(snap.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  auto read = [&](const char* name, std::size_t n) {
    std::vector<double> v(n);
    hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    REQUIRE(d >= 0);
    CHECK(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0);
    H5Dclose(d);
    return v;
  };
  const std::size_t n = a_id.size();
  const std::vector<double> id = read("id", n), xy = read("x", 2 * n);
  H5Fclose(f);
  CHECK(id == run->state().values("id"));
  REQUIRE(is_permutation_of_build_order(id));
  std::vector<double> b_x(n);
  for (std::size_t r = 0; r < n; ++r) b_x[r] = xy[2 * r];
  CHECK(max_diff(a_x, a_id, b_x, id, map) < 1e-9 * spread(a_x));
  // without the id the rows do not match
  double unmatched = 0;
  for (std::size_t r = 0; r < n; ++r) unmatched = std::max(unmatched, std::abs(a_x[r] - b_x[r]));
  CHECK(unmatched > 0.1 * spread(a_x));
}

TEST_CASE("reorder: a negative reorder_every is refused", "[reorder]") {
  SceneSpec s = blocks();
  s.reorder_every = -1;
  CHECK_THROWS_WITH(Simulation::create(s), Catch::Contains("reorder_every"));
}
