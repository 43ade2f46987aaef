// Named, read-only access to per-particle quantities, shared by the step
// view of hooks (reductions, values), the snapshot writer and the field list
// users see (sphlua --list-fields, docs/fields.md). Two kinds of names:
//  - the fields of the field table (particles/field_table.hpp): a scalar
//    field by its name, a vector or tensor field by its components (the
//    table's prefix and the axes: vx, vy; s_xx, s_xy, ...);
//  - the derived quantities below (speed, the Cauchy stress, von Mises).
// Only the quantities of fields the scene allocated are listed.
#pragma once
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "particles/field_visit.hpp"

namespace sphlua {

using ScalarGetter = std::function<Real(std::size_t)>;

// A quantity computed from the fields, not stored.
struct DerivedQuantity {
  const char* name;  // with "ab" for the six components of a symmetric 3 x 3 tensor
  FieldOwner needs;
  const char* units;
  const char* meaning;
};
inline constexpr DerivedQuantity kDerivedQuantities[] = {
    {"speed", FieldOwner::Always, "m/s", "the magnitude of v"},
    {"sigma_ab", FieldOwner::Always, "Pa", "Cauchy stress -p I + S (tension positive), components xx, xy, xz, yy, yz, zz"},
    {"von_mises", FieldOwner::Strength, "Pa", "von Mises equivalent stress sqrt(3/2 S:S)"},
};

inline constexpr const char* kAxes[3] = {"x", "y", "z"};

// The scalar names of a table field's components in dimension D (empty for
// a field whose components are not offered).
inline std::vector<std::string> component_names(const FieldInfo& f, int D) {
  std::vector<std::string> out;
  const std::string p = f.prefix;
  if (p == "-") return out;
  switch (f.storage) {
    case FieldStorage::Real:
    case FieldStorage::Int:
    case FieldStorage::Byte: out.push_back(f.name); break;
    case FieldStorage::Vec:
      for (int d = 0; d < D; ++d) out.push_back(p + kAxes[d]);
      break;
    case FieldStorage::Mat:
    case FieldStorage::Mat3: {
      const int n = f.storage == FieldStorage::Mat3 ? 3 : D;
      for (int a = 0; a < n; ++a)
        for (int b = a; b < n; ++b) out.push_back(p + kAxes[a] + kAxes[b]);
      break;
    }
  }
  return out;
}

template <int D>
std::map<std::string, ScalarGetter> scalar_fields(const Particles<D>& P) {
  std::map<std::string, ScalarGetter> f;
  visit_field_info(P, [&](const FieldInfo& info, const auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    const std::vector<std::string> names = component_names(info, D);
    if (names.empty()) return;
    const auto* field = &v;
    if constexpr (std::is_arithmetic_v<T>) {
      f[names[0]] = [field](std::size_t i) { return static_cast<Real>((*field)[i]); };
    } else if constexpr (T::ColsAtCompileTime == 1) {
      for (int d = 0; d < D; ++d) f[names[d]] = [field, d](std::size_t i) { return (*field)[i][d]; };
    } else {
      std::size_t k = 0;
      for (int a = 0; a < T::RowsAtCompileTime; ++a)
        for (int b = a; b < T::ColsAtCompileTime; ++b)
          f[names[k++]] = [field, a, b](std::size_t i) { return (*field)[i](a, b); };
    }
  });
  f["speed"] = [&P](std::size_t i) { return P.v[i].norm(); };
  // Cauchy stress (tension positive): -p I + S
  const bool strength = P.fields.strength;
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b) {
      const bool diag = a == b;
      f[std::string("sigma_") + kAxes[a] + kAxes[b]] = [&P, a, b, diag, strength](std::size_t i) {
        Real s = diag ? -P.p[i] : 0.0;
        if (strength) s += P.S[i](a, b);
        return s;
      };
    }
  if (strength)
    f["von_mises"] = [&P](std::size_t i) {
      const Mat3& S = P.S[i];
      return std::sqrt(1.5 * (S.array() * S.array()).sum());
    };
  return f;
}

}  // namespace sphlua
