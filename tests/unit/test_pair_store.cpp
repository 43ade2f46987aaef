// The "store" policy (neighbors/pair_store.hpp) against recomputing: the
// continuity, momentum and work passes give bitwise the same sums whether W,
// grad W and the pair forces are kept per pair slot or recomputed from the
// kernel. The engine runs one policy per dimension (1-D and 2-D store), so
// the two are compared here, pass by pass, on a 2-D state of two bodies in
// compression-only contact with every kind of per-particle state, for the
// flag sets whose code differs most: strength with AV, switch, artificial
// stress and XSPH; hydro with AV; hydro without AV (its own pressure work
// from the density rate).
#include <catch2/catch.hpp>

#include <memory>
#include <random>
#include <vector>

#include "kernels/cubic_spline.hpp"
#include "physics/continuity_pass.hpp"
#include "physics/momentum_pass.hpp"
#include "physics/work_pass.hpp"
#include "pipeline/pass_factories.hpp"

using namespace sphlua;

namespace {

using Vec = Dim<2>::Vec;
using Mat = Dim<2>::Mat;

// Two 12 x 12 blocks on a lattice of spacing dx, touching along x = 0 and
// closing, each particle's state perturbed at random (the same seed for
// both policies).
struct Blocks {
  static constexpr Real dx = 1e-3, hdx = 1.3;
  Particles<2> P;
  PairList<2> pairs;
  PairStore<2> store;
  std::vector<unsigned char> active, closed{0, 1, 1, 0};
  std::vector<Vec> bf{2, Vec::Zero()}, bpf{4, Vec::Zero()};
  std::vector<Mat> sw;
  CutPairs cut;
  std::unique_ptr<StepContext<2>> ctx;

  explicit Blocks(const PairFlags& f) {
    FieldSet fs;
    fs.strength = f.strength;
    fs.viscosity = f.viscosity;
    fs.artificial_stress = f.artificial_stress;
    fs.xsph = f.xsph;
    fs.work_velocity = f.viscosity;
    const int side = 12;
    P.allocate(2 * side * side, fs);
    std::mt19937 rng(7);
    std::uniform_real_distribution<Real> u(-1.0, 1.0);
    std::size_t k = 0;
    for (int b = 0; b < 2; ++b)
      for (int iy = 0; iy < side; ++iy)
        for (int ix = 0; ix < side; ++ix, ++k) {
          const Real x0 = b == 0 ? -(ix + 0.5) * dx : (ix + 0.5) * dx;
          P.x[k] = Vec(x0 + 0.05 * dx * u(rng), (iy + 0.5) * dx + 0.05 * dx * u(rng));
          P.v[k] = Vec(b == 0 ? 20.0 : -20.0, 0.0) + Vec(5.0 * u(rng), 5.0 * u(rng));
          P.m[k] = 7850.0 * dx * dx;
          P.rho[k] = 7850.0 * (1.0 + 0.01 * u(rng));
          P.rho0[k] = 7850.0;
          P.h[k] = hdx * dx;
          P.p[k] = 1e8 * u(rng);
          P.c[k] = 5000.0 * (1.0 + 0.1 * u(rng));
          P.body[k] = b;
          P.id[k] = static_cast<int>(k);
          if (f.strength) P.S[k] << 1e7 * u(rng), 2e7 * u(rng), 0, 2e7 * u(rng), 1e7 * u(rng), 0, 0, 0, 1e7 * u(rng);
          if (f.artificial_stress) P.R[k] << 1e3 * u(rng), 0, 0, 1e3 * u(rng);
          if (f.viscosity) P.alpha_av[k] = 0.5 + 0.5 * u(rng);  // as a switch leaves it
        }
    ctx = std::make_unique<StepContext<2>>(StepContext<2>{P, pairs, active, bf, bpf, closed, sw, 0.0});
    ctx->bodies = 2;
    ctx->cut_pairs = &cut;
    ctx->store = &store;
    pairs.skin = 0.2;
  }
};

template <PairFlags F, bool Store>
struct Result {
  std::vector<Real> drho, de_new, de_old;
  std::vector<Vec> a, a_av, v_xsph;
  std::vector<Mat> L;
};

// The three pair passes of one policy. Storing (what 2-D scenes run): the
// engine library's own variants, from its factories; recomputing (what 3-D
// runs): instantiated here for D = 2, which the library does not build.
struct PairPasses {
  std::unique_ptr<Pass<2>> continuity, momentum, work;
};

PairPassOptions pass_options() {
  PairPassOptions o;
  o.av = ViscosityParams{1.0, 1.5, 0.1};
  o.art_stress_w_dx = CubicSpline<2>::W(1.0 / Blocks::hdx, 1.0);
  o.art_stress_n = 4.0;
  o.xsph_eps = 0.5;
  o.hdx = Blocks::hdx;
  o.contact = true;
  o.multibody = true;
  return o;
}

template <PairFlags F, bool Store>
PairPasses pair_passes(const PairPassOptions& o) {
  if constexpr (Store) {
    static_assert(kStorePairs<2>, "the library's 2-D variants store");
    return {make_continuity_pass<2>(F, o, nullptr), make_momentum_pass<2>(F, o), make_work_pass<2>(F, o)};
  } else {
    const auto asw = o.art_stress_weight<2>();
    return {std::make_unique<ContinuityPass<2, F, false>>(o.hdx, o.contact),
            std::make_unique<MomentumPass<2, F, false>>(o.av, asw, o.activity(), o.multibody),
            std::make_unique<WorkPass<2, F, false>>(o.av, asw, o.xsph_eps, o.activity())};
  }
}

// One force evaluation (neighbours, continuity, momentum), a kick, and the
// next step's work pass on the old pairs, under one policy.
template <PairFlags F, bool Store>
Result<F, Store> evaluate() {
  Blocks s(F);
  const PairPassOptions o = pass_options();
  const auto neighbours = make_neighbour_pass<2>(false, 0.2, Store);
  const PairPasses passes = pair_passes<F, Store>(o);
  neighbours->run(*s.ctx);
  passes.continuity->run(*s.ctx);
  passes.momentum->run(*s.ctx);
  for (std::size_t i = 0; i < s.P.owned; ++i) s.P.v[i] += 1e-8 * s.P.a[i];
  passes.work->run(*s.ctx);
  Result<F, Store> r;
  r.drho = s.P.drho;
  r.de_new = s.P.de_new;
  r.de_old = s.P.de_old;
  r.a = s.P.a;
  if (F.viscosity) r.a_av = s.P.a_av;
  if (F.xsph) r.v_xsph = s.P.v_xsph;
  if (F.strength) r.L = s.P.L;
  // the contact did act: some pairs between the bodies are active, some cut
  long on = 0, off = 0;
  s.pairs.for_each_far([&](std::size_t k, const Pair<2>& pr) {
    if (s.P.body[pr.i] != s.P.body[pr.j]) (s.active[k] ? on : off) += 1;
  });
  CHECK(on > 0);
  return r;
}

template <PairFlags F>
void same_either_way() {
  const auto stored = evaluate<F, true>();
  const auto recomputed = evaluate<F, false>();
  CHECK(stored.drho == recomputed.drho);
  CHECK(stored.L == recomputed.L);
  CHECK(stored.a == recomputed.a);
  CHECK(stored.a_av == recomputed.a_av);
  CHECK(stored.de_new == recomputed.de_new);
  CHECK(stored.de_old == recomputed.de_old);
  CHECK(stored.v_xsph == recomputed.v_xsph);
}

}  // namespace

TEST_CASE("pair store: strength, AV with per-particle alpha, artificial stress, XSPH: bitwise the sums of the recomputed pairs", "[pairs]") {
  same_either_way<PairFlags{.viscosity = true, .strength = true, .artificial_stress = true, .xsph = true}>();
}

TEST_CASE("pair store: hydro with AV: bitwise the sums of the recomputed pairs", "[pairs]") {
  same_either_way<PairFlags{.viscosity = true}>();
}

TEST_CASE("pair store: hydro without AV (own work from the density rate): bitwise the sums of the recomputed pairs", "[pairs]") {
  same_either_way<PairFlags{}>();
}
