// The guards' fast path: one parallel pass over the particles that tells
// whether any guard could fire (rho not positive, a field not finite, a
// particle outside the domain or too fast). It only answers yes or no; on a
// yes the caller runs its per-check scans, which name the field and the
// lowest failing particle exactly as before. One OpenMP region per step
// instead of one per field, and a finiteness test that vectorises (an
// exponent-bit test, OR-reduced) where Eigen's allFinite() per element and
// the early-exit scans did not.
#pragma once
#include <algorithm>
#include <bit>
#include <cstdint>
#include <type_traits>

#include "particles/field_visit.hpp"
#include "particles/particles.hpp"

namespace sphlua {

namespace detail {

// A per-particle field's coefficients as one flat array of doubles.
template <class T>
constexpr std::size_t coefficients_per_particle() {
  if constexpr (std::is_same_v<T, double>) return 1;
  else {
    static_assert(sizeof(T) == static_cast<std::size_t>(T::SizeAtCompileTime) * sizeof(double),
                  "a field type with padding: scan it coefficient by coefficient");
    return static_cast<std::size_t>(T::SizeAtCompileTime);
  }
}
template <class T>
const double* coefficients(const std::vector<T>& f) {
  if constexpr (std::is_same_v<T, double>) return f.data();
  else return reinterpret_cast<const double*>(f.data());  // Eigen fixed-size storage: its coefficients first
}

}  // namespace detail

// Whether any particle in [0, P.owned) fails a guard: rho > 0, every field
// finite, x in [lo, hi], |v| <= max_speed (when max_speed > 0). The
// predicates are the ones check_state's per-check scans use, so a "no" here
// means those scans would find nothing. The scan is bound by memory
// bandwidth (it reads every field once), so each field is streamed linearly,
// its coefficients as one flat array, in one parallel region with no barrier
// between the fields.
template <int D, class Vec>
bool state_suspect(const Particles<D>& P, const Vec& lo, const Vec& hi, double max_speed) {
  const long n = static_cast<long>(P.owned);
  const bool speed_limit = max_speed > 0;
  bool bad = false;
#pragma omp parallel reduction(|| : bad) if (n > 4096)
  {
    bool local = false;
    // Non-short-circuit operators, so that the loops have no branches.
#pragma omp for schedule(static) nowait
    for (long k = 0; k < n; ++k) {
      bool ok = P.rho[k] > 0;
      for (int d = 0; d < D; ++d) ok = ok & (P.x[k][d] >= lo[d]) & (P.x[k][d] <= hi[d]);
      local |= (!ok) | (speed_limit & (P.v[k].norm() > max_speed));
    }
    visit_fields(P, [&](const char*, const auto& f) {
      using T = typename std::decay_t<decltype(f)>::value_type;
      if constexpr (!std::is_integral_v<T>) {
        const double* p = detail::coefficients(f);
        const long m = n * static_cast<long>(detail::coefficients_per_particle<T>());
        // NaN and Inf have every exponent bit set; adding one to the exponent
        // field then carries into the sign bit, which the OR keeps. Integer
        // AND, ADD and OR only: the loop vectorises with SSE2.
        constexpr std::uint64_t exp = 0x7ff0000000000000ull, one = 0x0010000000000000ull;
        std::uint64_t acc = 0;
#pragma omp for schedule(static) nowait
        for (long k = 0; k < m; ++k) acc |= (std::bit_cast<std::uint64_t>(p[k]) & exp) + one;
        local |= (acc >> 63) != 0;
      }
    });
    bad = bad || local;
  }
  return bad;
}

}  // namespace sphlua
