#include "io/snapshot_writer.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "io/atomic_file.hpp"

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

}  // namespace

SnapshotWriter::SnapshotWriter(std::string dir, std::string name, int dim) : name_(std::move(name)), dim_(dim) {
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
  h5_file_ = name_ + ".h5";
  h5_path_ = (d / h5_file_).string();
  xdmf_path_ = (d / (name_ + ".xdmf")).string();

  // We report errors ourselves, with the path; HDF5's stack dump on stderr
  // would only bury the message.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const H5Ops h5(h5_path_);
  file_ = H5Fcreate(h5_path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) h5.fail("cannot create file (permissions? file open elsewhere?)");
  try {
    h5.attribute(file_, "dim", H5T_STD_I32LE, H5T_NATIVE_INT, dim_, "/");
    h5.attribute_string(file_, "sphlua_version", SPHLUA_VERSION, "/");
    h5.group(file_, "snapshots", "/snapshots");
    h5.check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "cannot flush");
    write_xdmf();  // valid (empty) index from the start; also checks the directory is writable
  } catch (...) {
    H5Fclose(file_);
    file_ = -1;
    throw;
  }
}

SnapshotWriter::~SnapshotWriter() {
  try {
    close();
  } catch (...) {
  }
}

void SnapshotWriter::check_open() const {
  if (file_ < 0) throw std::logic_error("SnapshotWriter: " + h5_path_ + " is already closed");
}

void SnapshotWriter::write(long step, double time, const std::vector<FieldData>& fields) {
  check_open();
  // Validate everything first so that a malformed call writes nothing.
  long n = -1;
  const FieldData* x = nullptr;
  std::set<std::string> names;
  for (const auto& f : fields) {
    if (!valid_link_name(f.name) || f.name == "position3")
      throw std::invalid_argument("SnapshotWriter: bad field name '" + f.name + "'");
    if (!names.insert(f.name).second) throw std::invalid_argument("SnapshotWriter: field '" + f.name + "' given twice");
    if (f.components < 1 || f.data.size() % static_cast<size_t>(f.components) != 0)
      throw std::invalid_argument(fmt::format("SnapshotWriter: field '{}' has {} values, not a multiple of {} components",
                                              f.name, f.data.size(), f.components));
    const long rows = static_cast<long>(f.data.size() / static_cast<size_t>(f.components));
    if (n >= 0 && rows != n)
      throw std::invalid_argument(fmt::format("SnapshotWriter: field '{}' has {} particles, others {}", f.name, rows, n));
    n = rows;
    if (f.name == "x") x = &f;
  }
  if (!x || x->components != dim_)
    throw std::invalid_argument(fmt::format("SnapshotWriter: fields must include positions 'x' with {} components", dim_));

  std::vector<double> pos3(static_cast<size_t>(n) * 3, 0.0);
  for (long i = 0; i < n; ++i)
    for (int c = 0; c < dim_; ++c) pos3[static_cast<size_t>(i * 3 + c)] = x->data[static_cast<size_t>(i * dim_ + c)];

  // The sequence number is taken even if writing fails, so a retry does not
  // collide with a half-written group.
  const std::string seq = fmt::format("{:06d}", next_seq_++);
  const std::string where = "/snapshots/" + seq;
  const H5Ops h5(h5_path_);
  {
    H5Handle g(h5.check_id(H5Gcreate2(file_, where.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                           "cannot create group " + where),
               H5Gclose);
    const long long step_ll = step, n_ll = n;
    h5.attribute(g.get(), "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, time, where);
    h5.attribute(g.get(), "step", H5T_STD_I64LE, H5T_NATIVE_LLONG, step_ll, where);
    h5.attribute(g.get(), "particles", H5T_STD_I64LE, H5T_NATIVE_LLONG, n_ll, where);
    for (const auto& f : fields)
      h5.dataset(g.get(), f.name, f.data.data(), static_cast<hsize_t>(n), static_cast<hsize_t>(f.components),
                 where + "/" + f.name);
    h5.dataset(g.get(), "position3", pos3.data(), static_cast<hsize_t>(n), 3, where + "/position3");
  }
  h5.check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "cannot flush after " + where);

  XdmfSnapshot entry{seq, time, n, {}};
  for (const auto& f : fields) entry.fields.push_back({f.name, f.components});
  index_.push_back(std::move(entry));
  write_xdmf();
}

void SnapshotWriter::write_series(const std::map<std::string, Series>& series) {
  check_open();
  for (const auto& [name, s] : series)
    if (s.t.size() != s.value.size())
      throw std::invalid_argument(
          fmt::format("SnapshotWriter: series '{}' has {} times but {} values", name, s.t.size(), s.value.size()));

  const H5Ops h5(h5_path_);
  const htri_t have = H5Lexists(file_, "series", H5P_DEFAULT);
  h5.check(have, "cannot look up /series");
  H5Handle root(have > 0 ? h5.check_id(H5Gopen2(file_, "series", H5P_DEFAULT), "cannot open /series")
                         : h5.check_id(H5Gcreate2(file_, "series", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                       "cannot create /series"),
                H5Gclose);
  std::set<std::string> used;
  for (const auto& [name, s] : series) {
    // Series names are free text from the deck; group names cannot hold '/'.
    std::string key = name;
    for (char& c : key)
      if (c == '/') c = '_';
    if (key.empty() || key == "." || key == "..") key = "_" + key;
    for (int k = 2; used.count(key); ++k) key = fmt::format("{}~{}", key, k);
    used.insert(key);

    const std::string where = "/series/" + key;
    const htri_t exists = H5Lexists(root.get(), key.c_str(), H5P_DEFAULT);
    h5.check(exists, "cannot look up " + where);
    if (exists > 0) h5.check(H5Ldelete(root.get(), key.c_str(), H5P_DEFAULT), "cannot replace " + where);
    H5Handle g = h5.group(root.get(), key, where);
    h5.attribute_string(g.get(), "name", name, where);
    h5.dataset(g.get(), "t", s.t.data(), s.t.size(), 1, where + "/t");
    h5.dataset(g.get(), "value", s.value.data(), s.value.size(), 1, where + "/value");
  }
  h5.check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "cannot flush after writing /series");
}

void SnapshotWriter::close() {
  if (file_ < 0) return;
  const hid_t f = file_;
  file_ = -1;
  H5Ops(h5_path_).check(H5Fclose(f), "cannot close file");
}

void SnapshotWriter::write_xdmf() const { write_text_atomic(xdmf_path_, xdmf_document(h5_file_, name_, dim_, index_)); }

}  // namespace sphlua
