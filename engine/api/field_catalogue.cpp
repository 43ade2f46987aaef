// The field list users see, from the field table, the derived quantities
// (diagnostics/field_access.hpp) and the default snapshot set
// (io/snapshot_fields.hpp).
#include <algorithm>

#include "api/simulation.hpp"
#include "diagnostics/field_access.hpp"
#include "io/snapshot_fields.hpp"

namespace sphlua {

namespace {
bool in_default_snapshot(const std::string& name) {
  return std::find(std::begin(kDefaultSnapshotFields), std::end(kDefaultSnapshotFields), name) !=
         std::end(kDefaultSnapshotFields);
}
const char* storage_name(FieldStorage s) {
  switch (s) {
    case FieldStorage::Real: return "scalar";
    case FieldStorage::Int: return "integer";
    case FieldStorage::Byte: return "flag";
    case FieldStorage::Vec: return "vector";
    case FieldStorage::Mat: return "tensor D x D";
    case FieldStorage::Mat3: return "tensor 3 x 3";
  }
  return "?";
}
}  // namespace

std::vector<FieldDescription> field_catalogue() {
  std::vector<FieldDescription> out;
  for (const FieldInfo& f : kFieldTable) {
    FieldDescription d;
    d.name = f.name;
    d.storage = storage_name(f.storage);
    d.units = f.units;
    d.meaning = f.meaning;
    d.effect = field_owner_name(f.owner);
    d.scalars = component_names(f, 3);
    if (in_default_snapshot(d.name)) d.in_snapshots = {d.name};
    out.push_back(std::move(d));
  }
  for (const DerivedQuantity& q : kDerivedQuantities) {
    FieldDescription d;
    d.stored = false;
    d.storage = "scalar";
    d.units = q.units;
    d.meaning = q.meaning;
    d.effect = field_owner_name(q.needs);
    const std::string name = q.name;
    if (name.size() > 3 && name.compare(name.size() - 3, 3, "_ab") == 0) {
      const std::string base = name.substr(0, name.size() - 2);
      d.name = base + "ab";
      for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) d.scalars.push_back(base + kAxes[a] + kAxes[b]);
    } else {
      d.name = name;
      d.scalars = {name};
    }
    for (const auto& scalar : d.scalars)
      if (in_default_snapshot(scalar)) d.in_snapshots.push_back(scalar);
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace sphlua
