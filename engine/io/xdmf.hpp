// XDMF text describing the snapshots of a SnapshotWriter file, so ParaView
// (Xdmf3 or Xdmf reader) opens the run as a time series of point clouds.
// Pure text generation: no HDF5 here.
#pragma once
#include <string>
#include <vector>

namespace sphlua {

struct XdmfField {
  std::string name;
  int components = 1;
};

struct XdmfSnapshot {
  std::string group;  // "000003": the snapshot's group under /snapshots
  double time = 0;
  long particles = 0;
  std::vector<XdmfField> fields;
};

// Layout: Xdmf Version="3.0" / Domain / Grid (Collection, Temporal) holding one
// Uniform Grid per snapshot with Time, Polyvertex topology, Geometry XYZ from
// <h5_file>:/snapshots/<group>/position3, and per field:
//   1 component                       -> Scalar
//   3 components in 3-D               -> Vector
//   9 components in 3-D               -> Tensor
//   anything else (2-D vectors, 2x2 tensors, ...) -> one Scalar per component,
//     read with a HyperSlab of the [n, c] dataset and named <field>_x, _y, _z
//     (c == dim), <field>_xx, _xy, ... (c == dim*dim) or <field>_0, _1, ...
// ParaView's Vector/Tensor types need 3/9 components, and padding would
// duplicate data on disk; the split scalars keep the HDF5 file a plain copy
// of the fields. `h5_file` is the HDF5 file name relative to the XDMF file.
std::string xdmf_document(const std::string& h5_file, const std::string& title, int dim,
                          const std::vector<XdmfSnapshot>& snapshots);

}  // namespace sphlua
