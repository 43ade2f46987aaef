#include "io/snapshot_writer.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <string_view>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"

#ifndef SPHLUA_VERSION
#define SPHLUA_VERSION "unknown"
#endif

namespace sphlua {

static_assert(std::is_same_v<hid_t, std::int64_t>, "SnapshotWriter stores hid_t as int64_t");

namespace {

// Owns one HDF5 identifier; closing failures in destructors are ignored
// (the explicit error paths have already thrown by then).
class H5Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Handle(hid_t id, Closer closer) : id_(id), close_(closer) {}
  ~H5Handle() {
    if (id_ >= 0) close_(id_);
  }
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  Closer close_;
};

// All HDF5 failures surface as one message: file, object, operation.
class H5Ops {
 public:
  explicit H5Ops(const std::string& path) : path_(path) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("HDF5 output " + path_ + ": " + what);
  }
  void check(herr_t rc, const std::string& what) const {
    if (rc < 0) fail(what);
  }
  hid_t check_id(hid_t id, const std::string& what) const {
    if (id < 0) fail(what);
    return id;
  }

  H5Handle group(hid_t parent, const std::string& name, const std::string& where) const {
    return {check_id(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     "cannot create group " + where),
            H5Gclose};
  }

  // Scalar attribute of a fixed HDF5 type from a native value.
  template <class T>
  void attribute(hid_t obj, const char* name, hid_t file_type, hid_t mem_type, const T& value,
                 const std::string& where) const {
    H5Handle space(check_id(H5Screate(H5S_SCALAR), "cannot create dataspace"), H5Sclose);
    H5Handle a(check_id(H5Acreate2(obj, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                        fmt::format("cannot create attribute {} on {}", name, where)),
               H5Aclose);
    check(H5Awrite(a.get(), mem_type, &value), fmt::format("cannot write attribute {} on {}", name, where));
  }

  // Variable-length UTF-8: h5py then reads a str, not bytes.
  void attribute_string(hid_t obj, const char* name, const std::string& value, const std::string& where) const {
    H5Handle type(check_id(H5Tcopy(H5T_C_S1), "cannot copy string type"), H5Tclose);
    check(H5Tset_size(type.get(), H5T_VARIABLE), "cannot make string type variable-length");
    check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "cannot set string character set");
    const char* text = value.c_str();
    attribute(obj, name, type.get(), type.get(), text, where);
  }

  // float64 dataset of shape [rows] (cols == 1) or [rows, cols].
  void dataset(hid_t parent, const std::string& name, const double* data, hsize_t rows, hsize_t cols,
               const std::string& where) const {
    const hsize_t dims[2] = {rows, cols};
    H5Handle space(check_id(H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), "cannot create dataspace for " + where),
                   H5Sclose);
    H5Handle ds(check_id(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                                    H5P_DEFAULT),
                         "cannot create dataset " + where),
                H5Dclose);
    if (rows * cols > 0)  // HDF5 rejects a null buffer even for zero elements
      check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "cannot write dataset " + where);
  }

 private:
  std::string path_;
};

bool valid_link_name(const std::string& s) { return !s.empty() && s != "." && s.find('/') == std::string::npos; }


// The core driver's own buffer, tracked through the file-image callbacks so
// that the finished file is written straight from it: no copy of the image
// (H5Fget_file_image's copy was a whole file's worth of peak memory).
struct CoreBuffer {
  void* mem = nullptr;
  std::size_t size = 0;
};

void* core_malloc(std::size_t size, H5FD_file_image_op_t, void* udata) {
  auto* b = static_cast<CoreBuffer*>(udata);
  b->mem = std::malloc(size);
  b->size = b->mem ? size : 0;
  return b->mem;
}
void* core_memcpy(void* dest, const void* src, std::size_t size, H5FD_file_image_op_t, void*) {
  return std::memcpy(dest, src, size);
}
void* core_realloc(void* ptr, std::size_t size, H5FD_file_image_op_t, void* udata) {
  auto* b = static_cast<CoreBuffer*>(udata);
  void* x = std::realloc(ptr, size);
  if (x) { b->mem = x; b->size = size; }
  return x;
}
herr_t core_free(void* ptr, H5FD_file_image_op_t, void* udata) {
  auto* b = static_cast<CoreBuffer*>(udata);
  if (ptr == b->mem) { b->mem = nullptr; b->size = 0; }
  std::free(ptr);
  return 0;
}
// The property list and the driver share the one CoreBuffer (it outlives both).
void* core_udata_copy(void* udata) { return udata; }
herr_t core_udata_free(void*) { return 0; }

// An open file's superblock says "open for writing"; H5Fget_file_image
// clears that in its copy, and so do we in the bytes we write, so that the
// file is byte for byte what it was with the copy (measured: the one
// difference without this was that flag). HDF5 rewrites the superblock at
// close, so editing the driver's buffer here is harmless.
void clear_status_flags(unsigned char* image, std::size_t size) {
  static const unsigned char signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  if (size < 24 || std::memcmp(image, signature, 8) != 0) return;  // no superblock at 0: a user block, not ours
  const unsigned version = image[8];
  if (version <= 1) std::memset(image + 20, 0, 4);  // versions 0 and 1: 4 bytes of flags at 20
  else image[11] = 0;                                // versions 2 and 3: 1 byte at 11
}

// Builds an HDF5 file in memory (the core driver, no backing store) and
// writes its bytes with write_file_durable: under a temporary name, renamed
// over `path`. A reader, a kill or a full disk sees the old file or the new
// one, never a torn one, and HDF5 itself never meets an I/O error (HDF5 1.10
// crashes at exit on a file whose close failed on a full disk). The bytes
// written are the first EOA bytes of the driver's buffer after a flush:
// exactly what H5Fget_file_image would copy out (it reads them from the
// driver), without the copy. `fill(file, h5)` writes the content.
template <class Fill>
void write_h5_atomic(const std::string& path, Fill fill) {
  const H5Ops h5(path);
  CoreBuffer buf;
  H5Handle fapl(h5.check_id(H5Pcreate(H5P_FILE_ACCESS), "cannot create file access properties"), H5Pclose);
  h5.check(H5Pset_fapl_core(fapl.get(), 1 << 20, 0), "cannot select the in-memory driver");
  H5FD_file_image_callbacks_t cb{core_malloc, core_memcpy, core_realloc, core_free,
                                 core_udata_copy, core_udata_free, &buf};
  h5.check(H5Pset_file_image_callbacks(fapl.get(), &cb), "cannot set the in-memory driver's callbacks");
  H5Handle f(h5.check_id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), "cannot create the file in memory"),
             H5Fclose);
  fill(f.get(), h5);
  h5.check(H5Fflush(f.get(), H5F_SCOPE_GLOBAL), "cannot flush the file in memory");
  const ssize_t size = H5Fget_file_image(f.get(), nullptr, 0);  // the size only: no copy
  if (size <= 0 || !buf.mem || static_cast<std::size_t>(size) > buf.size) h5.fail("cannot take the file image");
  clear_status_flags(static_cast<unsigned char*>(buf.mem), static_cast<std::size_t>(size));
  // Not fsync'ed: a kill cannot tear a renamed file, and a sync per snapshot
  // would cost more than the snapshot (checkpoints are synced).
  write_file_durable(path, std::string_view(static_cast<const char*>(buf.mem), static_cast<std::size_t>(size)), false);
}

bool snapshot_file_name(const std::string& name, long& seq) {
  if (name.size() < 9 || name.compare(name.size() - 3, 3, ".h5") != 0) return false;
  const std::string digits = name.substr(0, name.size() - 3);
  if (digits.find_first_not_of("0123456789") != std::string::npos) return false;
  seq = std::stol(digits);
  return true;
}

}  // namespace

SnapshotWriter::SnapshotWriter(std::string dir, std::string name, int dim) : SnapshotWriter(dir, name, dim, {}) {}

SnapshotWriter::SnapshotWriter(std::string dir, std::string name, int dim, SnapshotIndex resume)
    : name_(std::move(name)), dim_(dim) {
  if (dim_ < 1 || dim_ > 3) throw std::invalid_argument(fmt::format("SnapshotWriter: dim must be 1, 2 or 3 (got {})", dim_));
  if (!valid_link_name(name_) || name_ == "..")
    throw std::invalid_argument("SnapshotWriter: output name '" + name_ + "' must be a plain file stem");
  if (dir.empty()) throw std::invalid_argument("SnapshotWriter: output directory is empty");

  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir, ec))
    throw std::runtime_error("cannot create output directory " + dir + ": " +
                             (ec ? ec.message() : std::string("not a directory")));
  const std::filesystem::path d(dir);
  dir_ = dir;
  h5_file_ = name_ + ".h5";
  snap_dir_ = name_ + "_snapshots";
  h5_path_ = (d / h5_file_).string();
  xdmf_path_ = (d / (name_ + ".xdmf")).string();
  next_seq_ = resume.next_seq;
  index_ = std::move(resume.entries);
  series_ = std::move(resume.series);

  // We report errors ourselves, with the path; HDF5's stack dump on stderr
  // would only bury the message.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::filesystem::create_directories(d / snap_dir_, ec);
  if (ec) throw std::runtime_error("cannot create snapshot directory " + (d / snap_dir_).string() + ": " + ec.message());
  // Snapshot files this run will not list (a previous run's, or those a
  // killed run wrote after the checkpoint a restart resumes from) go, so the
  // folder holds exactly the snapshots the index names.
  for (const auto& entry : std::filesystem::directory_iterator(d / snap_dir_, ec)) {
    long seq = 0;
    if (snapshot_file_name(entry.path().filename().string(), seq) && seq >= next_seq_)
      std::filesystem::remove(entry.path(), ec);
  }
  write_master();  // a valid (possibly empty) index from the start; also checks the directory is writable
  open_ = true;
}

SnapshotWriter::~SnapshotWriter() = default;

void SnapshotWriter::check_open() const {
  if (!open_) throw std::logic_error("SnapshotWriter: " + h5_path_ + " is already closed");
}

void SnapshotWriter::write(long step, double time, const std::vector<FieldData>& fields,
                           const std::map<std::string, Series>* series) {
  check_open();
  // Validate the sizes here, the rest in the one-field-at-a-time write.
  long n = -1;
  std::vector<FieldSpec> specs;
  for (const auto& f : fields) {
    if (f.components < 1 || f.data.size() % static_cast<size_t>(f.components) != 0)
      throw std::invalid_argument(fmt::format("SnapshotWriter: field '{}' has {} values, not a multiple of {} components",
                                              f.name, f.data.size(), f.components));
    const long rows = static_cast<long>(f.data.size() / static_cast<size_t>(f.components));
    if (n >= 0 && rows != n)
      throw std::invalid_argument(fmt::format("SnapshotWriter: field '{}' has {} particles, others {}", f.name, rows, n));
    n = rows;
    specs.push_back({f.name, f.components});
  }
  write(step, time, n, specs, [&](std::size_t k, std::vector<double>&) { return fields[k].data.data(); }, series);
}

void SnapshotWriter::write(long step, double time, long n, const std::vector<FieldSpec>& fields, const FieldFill& fill,
                           const std::map<std::string, Series>* series) {
  check_open();
  // Validate everything first so that a malformed call writes nothing.
  bool has_x = false;
  std::set<std::string> names;
  for (const auto& f : fields) {
    if (!valid_link_name(f.name) || f.name == "position3")
      throw std::invalid_argument("SnapshotWriter: bad field name '" + f.name + "'");
    if (!names.insert(f.name).second) throw std::invalid_argument("SnapshotWriter: field '" + f.name + "' given twice");
    if (f.components < 1)
      throw std::invalid_argument(fmt::format("SnapshotWriter: field '{}' has {} components", f.name, f.components));
    if (f.name == "x") has_x = f.components == dim_;
  }
  if (!has_x)
    throw std::invalid_argument(fmt::format("SnapshotWriter: fields must include positions 'x' with {} components", dim_));
  if (series) check_series(*series);
  if (n < 0) n = 0;

  // The sequence number is taken even if writing fails, so a retry does not
  // collide with a half-written file.
  const std::string seq = fmt::format("{:06d}", next_seq_++);
  const std::string path = (std::filesystem::path(dir_) / snap_dir_ / (seq + ".h5")).string();
  write_h5_atomic(path, [&](hid_t file, const H5Ops& h5) {
    const long long step_ll = step, n_ll = n;
    h5.attribute(file, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, time, "/");
    h5.attribute(file, "step", H5T_STD_I64LE, H5T_NATIVE_LLONG, step_ll, "/");
    h5.attribute(file, "particles", H5T_STD_I64LE, H5T_NATIVE_LLONG, n_ll, "/");
    h5.attribute(file, "dim", H5T_STD_I32LE, H5T_NATIVE_INT, dim_, "/");
    std::vector<double> scratch, pos3;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const auto& f = fields[k];
      const double* data = fill(k, scratch);
      h5.dataset(file, f.name, data, static_cast<hsize_t>(n), static_cast<hsize_t>(f.components), "/" + f.name);
      if (f.name == "x") {
        pos3.assign(static_cast<size_t>(n) * 3, 0.0);
        for (long i = 0; i < n; ++i)
          for (int c = 0; c < dim_; ++c) pos3[static_cast<size_t>(i * 3 + c)] = data[static_cast<size_t>(i * dim_ + c)];
      }
    }
    scratch = {};
    h5.dataset(file, "position3", pos3.data(), static_cast<hsize_t>(n), 3, "/position3");
  });

  XdmfSnapshot entry{seq, time, n, {}};
  for (const auto& f : fields) entry.fields.push_back({f.name, f.components});
  index_.push_back(std::move(entry));
  if (series) series_ = *series;
  write_master();
}

void SnapshotWriter::check_series(const std::map<std::string, Series>& series) const {
  for (const auto& [name, s] : series)
    if (s.t.size() != s.value.size())
      throw std::invalid_argument(
          fmt::format("SnapshotWriter: series '{}' has {} times but {} values", name, s.t.size(), s.value.size()));
}

void SnapshotWriter::write_series(const std::map<std::string, Series>& series) {
  check_open();
  check_series(series);
  series_ = series;
  write_master();
}

void SnapshotWriter::write_master() {
  write_h5_atomic(h5_path_, [&](hid_t file, const H5Ops& h5) {
    h5.attribute(file, "dim", H5T_STD_I32LE, H5T_NATIVE_INT, dim_, "/");
    h5.attribute_string(file, "sphlua_version", SPHLUA_VERSION, "/");
    {
      H5Handle snaps = h5.group(file, "snapshots", "/snapshots");
      for (const auto& e : index_) {
        const std::string target = snap_dir_ + "/" + e.group + ".h5";
        h5.check(H5Lcreate_external(target.c_str(), "/", snaps.get(), e.group.c_str(), H5P_DEFAULT, H5P_DEFAULT),
                 "cannot link /snapshots/" + e.group + " to " + target);
      }
    }
    H5Handle root = h5.group(file, "series", "/series");
    std::set<std::string> used;
    for (const auto& [name, s] : series_) {
      // Series names are free text from the deck; group names cannot hold '/'.
      std::string key = name;
      for (char& c : key)
        if (c == '/') c = '_';
      if (key.empty() || key == "." || key == "..") key = "_" + key;
      for (int k = 2; used.count(key); ++k) key = fmt::format("{}~{}", key, k);
      used.insert(key);
      const std::string where = "/series/" + key;
      H5Handle g = h5.group(root.get(), key, where);
      h5.attribute_string(g.get(), "name", name, where);
      h5.dataset(g.get(), "t", s.t.data(), s.t.size(), 1, where + "/t");
      h5.dataset(g.get(), "value", s.value.data(), s.value.size(), 1, where + "/value");
    }
  });
  write_xdmf();
}

SnapshotIndex SnapshotWriter::index() const { return {next_seq_, index_, series_}; }

void SnapshotWriter::close() { open_ = false; }

void SnapshotWriter::write_xdmf() const { write_text_atomic(xdmf_path_, xdmf_document(h5_file_, name_, dim_, index_)); }

}  // namespace sphlua
