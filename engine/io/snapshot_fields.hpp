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

// The names a snapshot writes: `wanted` (the deck's output.fields; empty:
// the default set) with x, body and id added where missing.
template <int D>
std::vector<std::string> snapshot_field_names(const Particles<D>& P, std::vector<std::string> want) {
  if (want.empty()) {
    want = {"x", "v", "a", "rho", "p", "e", "c", "m", "h", "body", "id", "sigma_xx"};
    if (P.fields.strength) want.insert(want.end(), {"S", "eps_p", "von_mises"});
    if (P.fields.viscosity) want.push_back("a_av");
  }
  auto has = [&](const char* f) { return std::find(want.begin(), want.end(), f) != want.end(); };
  if (!has("x")) want.insert(want.begin(), "x");
  if (!has("body")) want.push_back("body");
  if (!has("id")) want.push_back("id");
  return want;
}

// The specs and fills of the fields `names` (those this scene has; vector
// and tensor fields whole, the others through their scalar getters).
template <int D>
SnapshotFields<D> snapshot_fields(const Particles<D>& P, const std::map<std::string, ScalarGetter>& getters,
                                  const std::vector<std::string>& names) {
  SnapshotFields<D> out;
  auto vec = [&](const std::string& name, const std::vector<typename Dim<D>::Vec>& v) {
    out.specs.push_back({name, D});
    out.fills.push_back([&v](std::size_t first, std::size_t count, double* o) {
      for (std::size_t i = first; i < first + count; ++i)
        for (int d = 0; d < D; ++d) *o++ = v[i][d];
    });
  };
  for (const auto& w : names) {
    if (w == "x") vec("x", P.x);
    else if (w == "v") vec("v", P.v);
    else if (w == "a") vec("a", P.a);
    else if (w == "a_av" && P.fields.viscosity) vec("a_av", P.a_av);
    else if (w == "S" && P.fields.strength) {
      out.specs.push_back({"S", 9});
      out.fills.push_back([&P](std::size_t first, std::size_t count, double* o) {
        for (std::size_t i = first; i < first + count; ++i)
          for (int a = 0; a < 3; ++a) for (int b = 0; b < 3; ++b) *o++ = P.S[i](a, b);
      });
    } else if (auto it = getters.find(w); it != getters.end()) {
      out.specs.push_back({w, 1});
      const ScalarGetter* g = &it->second;
      out.fills.push_back([g](std::size_t first, std::size_t count, double* o) {
        for (std::size_t i = first; i < first + count; ++i) *o++ = (*g)(i);
      });
    }
  }
  return out;
}

}  // namespace sphlua
