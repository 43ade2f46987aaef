// Which fields a snapshot holds and how their rows are read from the
// particle arrays: the deck's output.fields, or the default set, and always
// x (the positions) and body and id (so that every snapshot can tell the
// bodies and the particles apart, in ParaView as in Python). The writer asks
// for blocks of rows of each field (from several threads): nothing is copied
// out of the particle arrays beyond one block.
#pragma once
#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "diagnostics/field_access.hpp"
#include "io/snapshot_writer.hpp"

namespace sphlua {

template <int D>
struct SnapshotFields {
  using Fill = std::function<void(std::size_t first, std::size_t count, double* out)>;
  std::vector<SnapshotWriter::FieldSpec> specs;
  std::vector<Fill> fills;
};

// The specs and fills of the fields `names` (those this scene has): a
// vector or tensor field of the table whole (D, D x D or 9 components, row
// by row), a scalar through its getter.
template <int D>
SnapshotFields<D> snapshot_fields(const Particles<D>& P, const std::map<std::string, ScalarGetter>& getters,
                                  const std::vector<std::string>& names) {
  SnapshotFields<D> out;
  for (const auto& w : names) {
    bool whole = false;
    visit_field_info(P, [&](const FieldInfo& info, const auto& v) {
      using T = typename std::decay_t<decltype(v)>::value_type;
      if constexpr (!std::is_arithmetic_v<T>) {
        if (w != info.name) return;
        whole = true;
        out.specs.push_back({w, static_cast<int>(T::SizeAtCompileTime)});
        out.fills.push_back([&v](std::size_t first, std::size_t count, double* o) {
          for (std::size_t i = first; i < first + count; ++i)
            for (int a = 0; a < T::RowsAtCompileTime; ++a)
              for (int b = 0; b < T::ColsAtCompileTime; ++b) *o++ = v[i](a, b);
        });
      }
    });
    if (whole) continue;
    if (auto it = getters.find(w); it != getters.end()) {
      out.specs.push_back({w, 1});
      const ScalarGetter* g = &it->second;
      out.fills.push_back([g](std::size_t first, std::size_t count, double* o) {
        for (std::size_t i = first; i < first + count; ++i) *o++ = (*g)(i);
      });
    }
  }
  return out;
}

// Whether `name` can be written: a vector or tensor field this scene has, or a scalar.
template <int D>
bool snapshot_field_known(const Particles<D>& P, const std::map<std::string, ScalarGetter>& getters,
                          const std::string& name) {
  bool found = getters.count(name) > 0;
  visit_field_info(P, [&](const FieldInfo& info, const auto&) { found = found || name == info.name; });
  return found;
}

// Every name output.fields takes in this scene, each once: the scalars
// (fields, components, derived quantities) and the vector and tensor fields
// written whole.
template <int D>
std::vector<std::string> snapshot_field_choices(const Particles<D>& P, const std::map<std::string, ScalarGetter>& getters) {
  std::vector<std::string> names;
  for (const auto& [name, g] : getters) names.push_back(name);
  visit_field_info(P, [&](const FieldInfo& info, const auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    if constexpr (!std::is_arithmetic_v<T>) names.push_back(info.name);
  });
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

// The fields of a snapshot when the deck does not list them (those the
// scene has, in this order).
inline constexpr const char* kDefaultSnapshotFields[] = {"x",  "v",  "a",        "rho", "p", "e",     "c",         "m",
                                                         "h",  "body", "id",     "sigma_xx", "S", "eps_p", "von_mises", "a_av"};

// The names a snapshot writes: `want` (the deck's output.fields; empty:
// the default set) with x, body and id added where missing.
template <int D>
std::vector<std::string> snapshot_field_names(const Particles<D>& P, const std::map<std::string, ScalarGetter>& getters,
                                              std::vector<std::string> want) {
  if (want.empty())
    for (const char* f : kDefaultSnapshotFields)
      if (snapshot_field_known(P, getters, f)) want.push_back(f);
  auto has = [&](const char* f) { return std::find(want.begin(), want.end(), f) != want.end(); };
  if (!has("x")) want.insert(want.begin(), "x");
  if (!has("body")) want.push_back("body");
  if (!has("id")) want.push_back("id");
  return want;
}

}  // namespace sphlua
