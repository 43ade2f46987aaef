// Compression-only contact, pair by pair (physics/continuity_pass.hpp): in a
// closed contact, a pair between two bodies is cut when it pulls while
// receding, and a cut pair rejoins only once back as close as it was when
// cut, not merely on approach (a rule that rejoins on approach at any
// distance flickers and ratchets the density up).
#include <catch2/catch.hpp>

#include <memory>
#include <vector>

#include "kernels/cubic_spline.hpp"
#include "neighbors/pair_list.hpp"
#include "physics/continuity_pass.hpp"

using namespace sphlua;

namespace {

// Two 1-D particles, one per body, in a closed contact whose net force is
// compressive (so the body rule keeps it closed): what the pair rule decides.
struct TwoBodies {
  using Vec = Dim<1>::Vec;
  using Mat = Dim<1>::Mat;
  static constexpr Real dx = 1e-3;
  Particles<1> P;
  PairList<1> pairs;
  std::vector<unsigned char> active, closed{0, 1, 1, 0};
  std::vector<Vec> bf, bpf;
  std::vector<Mat> sw;
  CutPairs cut;
  std::unique_ptr<StepContext<1>> ctx;
  ContinuityPass<1, PairFlags{}, false> pass{1.3, true};  // contact on; the pairs recomputed (no store)

  TwoBodies() {
    P.allocate(2, FieldSet{});
    for (int k = 0; k < 2; ++k) {
      P.m[k] = dx;
      P.rho[k] = 1.0;
      P.h[k] = 1.3 * dx;
      P.body[k] = k;
    }
    bf.assign(2, Vec::Zero());
    bpf.assign(4, Vec::Zero());
    bpf[0 * 2 + 1][0] = -1.0;  // body 0 (left) pushed away from body 1
    bpf[1 * 2 + 0][0] = 1.0;
    ctx = std::make_unique<StepContext<1>>(StepContext<1>{P, pairs, active, bf, bpf, closed, sw, 0.0});
    ctx->bodies = 2;
    ctx->cut_pairs = &cut;
  }
  // gap in lattice spacings, closing speed (> 0: approaching), pressure of both
  bool step(Real gap, Real closing, Real p) {
    P.x[0][0] = 0.0;
    P.x[1][0] = gap * dx;
    P.v[0][0] = 0.5 * closing;
    P.v[1][0] = -0.5 * closing;
    P.p[0] = P.p[1] = p;
    pairs.update<CubicSpline<1>>(P.x, P.h, &P.body, P.owned, true);
    REQUIRE(pairs.size() == 1);
    pass.run(*ctx);
    REQUIRE(closed[1] == 1);  // the body contact stays closed throughout
    bool on = false;
    pairs.for_each([&](std::size_t k, const Pair<1>&) { on = active[k]; });
    return on;
  }
};

}  // namespace

TEST_CASE("contact: a pair between bodies is cut when it pulls while receding, not otherwise", "[contact]") {
  TwoBodies t;
  CHECK(t.step(0.9, 1.0, -1e5));   // pulls, approaching: kept
  CHECK(t.step(0.9, -1.0, 1e5));   // pushes, receding: kept
  CHECK(t.cut.empty());
  CHECK_FALSE(t.step(0.9, -1.0, -1e5));  // pulls, receding: cut
  REQUIRE(t.cut.size() == 1);
  CHECK(t.cut.begin()->second == Approx(0.81 * TwoBodies::dx * TwoBodies::dx));
}

TEST_CASE("contact: a cut pair rejoins only once back as close as when it was cut", "[contact]") {
  TwoBodies t;
  REQUIRE_FALSE(t.step(0.9, -1.0, -1e5));  // cut at 0.9 dx
  CHECK_FALSE(t.step(1.2, -1.0, -1e5));    // further away
  CHECK_FALSE(t.step(1.0, 1.0, 1e5));      // approaching, touching, pushing: still out
  CHECK_FALSE(t.step(0.91, 1.0, 1e5));
  CHECK(t.step(0.9, 1.0, 1e5));            // back at the cutting distance: in
  CHECK(t.cut.empty());
  CHECK(t.step(0.85, 1.0, 1e5));
  // cut again at 0.95 dx: the new distance holds
  CHECK_FALSE(t.step(0.95, -1.0, -1e5));
  CHECK_FALSE(t.step(0.96, 1.0, 1e5));
  CHECK(t.step(0.94, 1.0, 1e5));
}

TEST_CASE("contact: a cut pair that leaves the support is forgotten", "[contact]") {
  TwoBodies t;
  REQUIRE_FALSE(t.step(0.9, -1.0, -1e5));
  REQUIRE(t.cut.size() == 1);
  // still within the support (2h = 2.6 dx): remembered
  CHECK_FALSE(t.step(2.5, -1.0, -1e5));
  CHECK(t.cut.size() == 1);
  t.P.x[1][0] = 3.0 * TwoBodies::dx;  // beyond it: no pair, forgotten
  t.pairs.update<CubicSpline<1>>(t.P.x, t.P.h, &t.P.body, t.P.owned, true);
  REQUIRE(t.pairs.size() == 0);
  t.pass.run(*t.ctx);
  CHECK(t.cut.empty());
  CHECK(t.step(1.5, 1.0, 1e5));  // back in the support: a new pair, in the closed contact
}
