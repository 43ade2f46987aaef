// Particle snapshots and time series in HDF5, plus an XDMF index for
// ParaView. HDF5 types stay out of this header.
//
// Every file is written whole under a temporary name, synced and renamed into
// place, and never modified afterwards: a kill, a full disk or a failing
// write at any moment leaves the earlier snapshots and the previous index
// readable (HDF5 files updated in place can be left unreadable by a write
// that fails half-way). Nothing stays open between writes, so the output can
// be read while a run is going.
//
// <dir>/<name>_snapshots/NNNNNN.h5   one snapshot, NNNNNN = 0-based sequence
//                         number, 6 digits (more past 999999); attributes on /:
//                         time (double), step (int64), particles (int64), dim
//     <field>             float64 [n] (1 component) or [n, components]
//     position3           float64 [n, 3]: field "x" padded with zeros
// <dir>/<name>.h5         the index, rewritten after each snapshot:
//   /                     attributes dim (int), sphlua_version (string)
//   /snapshots/NNNNNN     external link to / of <name>_snapshots/NNNNNN.h5, so
//                         f["/snapshots/000003/rho"] reads through it (h5py,
//                         ParaView and the HDF5 API follow external links)
//   /series/<name>/t, value float64 [samples]; attribute name = the series
//                         name as recorded ('/' becomes '_' in the group name)
// <dir>/<name>.xdmf: see io/xdmf.hpp; rewritten atomically with the index.
#pragma once
#include <cstdint>
#include <functional>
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

// What a writer has written: enough to resume it after a restart.
struct SnapshotIndex {
  long next_seq = 0;
  std::vector<XdmfSnapshot> entries;
  std::map<std::string, Series> series;
};

// "" when <dir>/<name>_snapshots holds each snapshot `entries` lists, with
// the time, the particle count and the fields it records; else what is
// wrong ("3 of the 10 snapshots it lists are missing (the first: ...)"),
// for a restart to refuse output it would not continue.
std::string check_snapshot_files(const std::string& dir, const std::string& name,
                                 const std::vector<XdmfSnapshot>& entries);

class SnapshotWriter {
 public:
  // Creates `dir` (and parents) if needed and starts an empty index in
  // <dir>/<name>.h5, removing snapshot files of an earlier run.
  // Throws std::invalid_argument for a bad dim or name, std::runtime_error
  // naming the path for anything the file system or HDF5 refuses.
  SnapshotWriter(std::string dir, std::string name, int dim);
  // Continues the index `resume` (from index() of an earlier writer): its
  // snapshot files are kept, later ones (sequence >= resume.next_seq) removed.
  SnapshotWriter(std::string dir, std::string name, int dim, SnapshotIndex resume);
  ~SnapshotWriter();
  SnapshotWriter(const SnapshotWriter&) = delete;
  SnapshotWriter& operator=(const SnapshotWriter&) = delete;

  // `fields` must include "x" with `dim` components; all fields must have the
  // same particle count. Names must be non-empty, unique, free of '/', and
  // not "position3". std::invalid_argument for malformed fields (nothing is
  // written), std::runtime_error for I/O failures.
  // `series`, if given, replaces the series the index holds.
  void write(long step, double time, const std::vector<FieldData>& fields,
             const std::map<std::string, Series>* series = nullptr);
  // The same, the values produced on demand: fill(k, first, count, out)
  // writes rows [first, first + count) of field k (count x components
  // values, row-major) to out. It is called for blocks of a few thousand
  // rows, from several threads at once (the engine's OpenMP threads), and
  // must be safe for that: reads only. The rows go from the block to the
  // file without a copy of the field or of the file in memory (a snapshot
  // of the 3-D bar took 0.38 kB per particle that way before, and touching
  // that much fresh memory per snapshot was most of its time).
  struct FieldSpec {
    std::string name;
    int components = 1;
  };
  using FieldFill = std::function<void(std::size_t k, std::size_t first, std::size_t count, double* out)>;
  void write(long step, double time, long n, const std::vector<FieldSpec>& fields, const FieldFill& fill,
             const std::map<std::string, Series>* series = nullptr);
  // Replaces the series under /series with `series`.
  void write_series(const std::map<std::string, Series>& series);
  // Ends writing; idempotent. Writing after close throws std::logic_error.
  void close();
  SnapshotIndex index() const;

  const std::string& h5_path() const { return h5_path_; }
  const std::string& xdmf_path() const { return xdmf_path_; }
  long snapshots_written() const { return static_cast<long>(index_.size()); }
  // Snapshot files whose datasets were written straight to the file, not
  // through HDF5 (see snapshot_writer.cpp); the rest went through HDF5.
  long direct_writes() const { return direct_writes_; }
  // Tests: false makes every snapshot go through HDF5's own writes, the
  // reference the direct writes must reproduce byte for byte.
  void set_direct_writes(bool on) { direct_ = on; }

 private:
  void check_open() const;
  void check_series(const std::map<std::string, Series>& series) const;
  void write_master();
  void write_xdmf() const;

  std::string h5_file_;   // "<name>.h5", as the XDMF refers to it
  std::string snap_dir_;  // "<name>_snapshots", relative to dir_
  std::string dir_, h5_path_, xdmf_path_, name_;
  int dim_;
  bool open_ = false;
  long next_seq_ = 0;
  std::vector<XdmfSnapshot> index_;
  std::map<std::string, Series> series_;
  bool direct_ = true;
  long direct_writes_ = 0;
  std::vector<std::vector<double>> blocks_;  // per thread, kept: fresh pages per snapshot cost more than the writes
};

}  // namespace sphlua
