// Particle snapshots and time series in one HDF5 file, plus an XDMF index
// for ParaView. HDF5 types stay out of this header.
//
// <dir>/<name>.h5:
//   /                       attributes dim (int), sphlua_version (string)
//   /snapshots/NNNNNN       NNNNNN = 0-based sequence number, 6 digits (more
//                           past 999999); attributes time (double),
//                           step (int64), particles (int64)
//     <field>               float64 [n] (1 component) or [n, components]
//     position3             float64 [n, 3]: field "x" padded with zeros
//   /series/<name>/t, value float64 [samples]; attribute name = the series
//                           name as recorded ('/' becomes '_' in the group name)
// <dir>/<name>.xdmf: see io/xdmf.hpp; rewritten atomically after each snapshot.
//
// The file is flushed after every snapshot and series write, so a crash
// loses at most the snapshot being written. It stays open (and, with HDF5's
// default file locking, locked) until close(): to read it while a run is
// going, set HDF5_USE_FILE_LOCKING=FALSE in the reader's environment.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "api/simulation.hpp"
#include "io/xdmf.hpp"

namespace sphlua {

struct FieldData {
  std::string name;
  int components = 1;
  std::vector<double> data;  // row-major n x components; integer fields as double
};

class SnapshotWriter {
 public:
  // Creates `dir` (and parents) if needed and truncates <dir>/<name>.h5.
  // Throws std::invalid_argument for a bad dim or name, std::runtime_error
  // naming the path for anything the file system or HDF5 refuses.
  SnapshotWriter(std::string dir, std::string name, int dim);
  ~SnapshotWriter();  // closes, swallowing errors: call close() to see them
  SnapshotWriter(const SnapshotWriter&) = delete;
  SnapshotWriter& operator=(const SnapshotWriter&) = delete;

  // `fields` must include "x" with `dim` components; all fields must have the
  // same particle count. Names must be non-empty, unique, free of '/', and
  // not "position3". std::invalid_argument for malformed fields (nothing is
  // written), std::runtime_error for I/O failures.
  void write(long step, double time, const std::vector<FieldData>& fields);
  // Writes (or replaces) every series given under /series.
  void write_series(const std::map<std::string, Series>& series);
  // Closes the file; idempotent. Writing after close throws std::logic_error.
  void close();

  const std::string& h5_path() const { return h5_path_; }
  const std::string& xdmf_path() const { return xdmf_path_; }
  long snapshots_written() const { return static_cast<long>(index_.size()); }

 private:
  void check_open() const;
  void write_xdmf() const;

  std::string h5_file_;  // "<name>.h5", as the XDMF refers to it
  std::string h5_path_, xdmf_path_, name_;
  int dim_;
  std::int64_t file_ = -1;  // hid_t
  long next_seq_ = 0;
  std::vector<XdmfSnapshot> index_;
};

}  // namespace sphlua
