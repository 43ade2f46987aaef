// The guards' fast path (diagnostics/state_scan.hpp) must say "suspect" for
// every value the per-check scans reject, in every field and component, at
// the first, a middle and the last particle, on 1 and 2 threads; and must not
// for values at the edge of the finite range.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "diagnostics/state_scan.hpp"
#include "parallel/threads.hpp"

using namespace sphlua;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Every field of a 2-D scene with all effects, finite, at rest inside [-1, 1]^2.
Particles<2> all_fields(std::size_t n) {
  FieldSet f;
  f.strength = f.viscosity = f.correction = f.artificial_stress = f.xsph = f.av_switch = f.friction =
      f.plane_stress = f.work_velocity = true;
  Particles<2> P;
  P.allocate(n, f);
  for (std::size_t i = 0; i < n; ++i) {
    P.rho[i] = 1000;
    P.x[i] = Dim<2>::Vec(0.5, -0.5);
  }
  P.resize_ghosts(7);  // ghosts are not scanned
  for (std::size_t i = n; i < P.size(); ++i) P.rho[i] = kNaN;
  return P;
}

// The double at coefficient c of particle i in every non-integer field, by name.
template <class F>
void each_coefficient(Particles<2>& P, std::size_t i, F&& f) {
  visit_fields(P, [&](const char* name, auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    if constexpr (std::is_same_v<T, double>) f(name, v[i]);
    else if constexpr (!std::is_integral_v<T>)
      for (int c = 0; c < T::SizeAtCompileTime; ++c) f(name, v[i].data()[c]);
  });
}

}  // namespace

TEST_CASE("state scan: a NaN or Inf anywhere is suspect, finite extremes are not", "[guards]") {
  const std::size_t n = 4099;  // above the parallel threshold, odd
  const Dim<2>::Vec lo(-1, -1), hi(1, 1);
  for (int threads : {1, 2}) {
    set_threads(threads);
    Particles<2> P = all_fields(n);
    REQUIRE_FALSE(state_suspect(P, lo, hi, 10.0));
    // Each coefficient at one of the first, a middle and the last particle, in turn.
    int checked = 0;
    const std::size_t where[3] = {0, n / 2, n - 1};
    for (std::size_t probe = 0; probe < 3; ++probe) {
      std::size_t c = 0;
      each_coefficient(P, where[probe], [&](const char* name, double& x) {
        if (c++ % 3 != probe) return;
        ++checked;
        const double keep = x;
        for (double bad : {kNaN, -kNaN, kInf, -kInf}) {
          x = bad;
          INFO("field " << name << ", particle " << where[probe] << ", value " << bad << ", threads " << threads);
          CHECK(state_suspect(P, lo, hi, 10.0));
        }
        const std::string field(name);
        if (field != "rho" && field != "x" && field != "v")  // those reject large finite values too
          for (double fine : {std::numeric_limits<double>::max(), -std::numeric_limits<double>::max()}) {
            x = fine;
            INFO("field " << name << ", particle " << where[probe] << ", value " << fine << ", threads " << threads);
            CHECK_FALSE(state_suspect(P, lo, hi, 10.0));
          }
        x = keep;
      });
    }
    CHECK(checked > 40);  // every coefficient of every field, once
    // rho not positive, a particle outside the domain, one too fast
    P.rho[n - 1] = 0;
    CHECK(state_suspect(P, lo, hi, 10.0));
    P.rho[n - 1] = 1000;
    P.x[n / 2][1] = 1.0;  // on the boundary: inside
    CHECK_FALSE(state_suspect(P, lo, hi, 10.0));
    P.x[n / 2][1] = std::nextafter(1.0, 2.0);
    CHECK(state_suspect(P, lo, hi, 10.0));
    P.x[n / 2][1] = 0;
    P.v[0] = Dim<2>::Vec(6, 8);  // |v| = 10: at the limit
    CHECK_FALSE(state_suspect(P, lo, hi, 10.0));
    CHECK(state_suspect(P, lo, hi, 9.99));
    CHECK_FALSE(state_suspect(P, lo, hi, 0.0));  // no speed limit
  }
  set_threads(1);
}
