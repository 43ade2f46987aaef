#include "io/snapshot_writer.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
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
#include <vector>

#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/temp_file.hpp"
#include "parallel/threads.hpp"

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
  hid_t release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }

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

  // No time stamps on any object (the same content gives the same bytes).
  H5Handle group(hid_t parent, const std::string& name, const std::string& where) const {
    H5Handle gcpl(check_id(H5Pcreate(H5P_GROUP_CREATE), "cannot create group properties"), H5Pclose);
    check(H5Pset_obj_track_times(gcpl.get(), 0), "cannot switch time stamps off");
    return {check_id(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT),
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
    H5Handle dcpl(check_id(H5Pcreate(H5P_DATASET_CREATE), "cannot create dataset properties"), H5Pclose);
    check(H5Pset_obj_track_times(dcpl.get(), 0), "cannot switch time stamps off");
    H5Handle ds(check_id(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(),
                                    H5P_DEFAULT),
                         "cannot create dataset " + where),
                H5Dclose);
    if (rows * cols > 0)  // HDF5 rejects a null buffer even for zero elements
      check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "cannot write dataset " + where);
  }

  // float64 dataset of shape [rows] or [rows, cols] with the snapshot
  // layout: contiguous, its space allocated at creation, never filled by
  // HDF5 (every byte is written by the caller), no time stamps (the same
  // content gives the same bytes).
  H5Handle snapshot_dataset(hid_t parent, const std::string& name, hsize_t rows, hsize_t cols,
                            const std::string& where) const {
    H5Handle dcpl(check_id(H5Pcreate(H5P_DATASET_CREATE), "cannot create dataset properties"), H5Pclose);
    check(H5Pset_layout(dcpl.get(), H5D_CONTIGUOUS), "cannot set the contiguous layout");
    check(H5Pset_alloc_time(dcpl.get(), H5D_ALLOC_TIME_EARLY), "cannot set the allocation time");
    check(H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER), "cannot set the fill time");
    check(H5Pset_obj_track_times(dcpl.get(), 0), "cannot switch time stamps off");
    const hsize_t dims[2] = {rows, cols};
    H5Handle space(check_id(H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), "cannot create dataspace for " + where),
                   H5Sclose);
    return {check_id(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                     "cannot create dataset " + where),
            H5Dclose};
  }

  // Rows [first, first + count) of a dataset of `cols` columns.
  void write_rows(hid_t ds, const double* data, hsize_t first, hsize_t count, hsize_t cols,
                  const std::string& where) const {
    const int rank = cols == 1 ? 1 : 2;
    const hsize_t start[2] = {first, 0}, size[2] = {count, cols};
    H5Handle file_space(check_id(H5Dget_space(ds), "cannot get the dataspace of " + where), H5Sclose);
    check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, size, nullptr),
          "cannot select rows of " + where);
    H5Handle mem_space(check_id(H5Screate_simple(rank, size, nullptr), "cannot create dataspace for " + where), H5Sclose);
    check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, data),
          "cannot write dataset " + where);
  }

 private:
  std::string path_;
};

bool valid_link_name(const std::string& s) { return !s.empty() && s != "." && s.find('/') == std::string::npos; }


// The core driver's own buffer, tracked through the file-image callbacks so
// that the finished file is written straight from it (no copy of the image).
// At the file's close the driver hands it back for freeing; it is kept
// instead, for the caller to write. Every block the driver took through these
// callbacks and did not give back is freed with this struct: HDF5 may open a
// file's driver more than once while creating it, and the block of a driver
// closed early must not outlive the file (it leaked, one per index file).
struct CoreBuffer {
  void* mem = nullptr;  // the image of the file closed last
  std::size_t size = 0;
  std::vector<std::pair<void*, std::size_t>> live;  // blocks not given back
  CoreBuffer() = default;
  CoreBuffer(const CoreBuffer&) = delete;
  CoreBuffer& operator=(const CoreBuffer&) = delete;
  ~CoreBuffer() {
    for (auto& block : live) std::free(block.first);
  }
  std::pair<void*, std::size_t>* find(void* p) {
    for (auto& block : live)
      if (block.first == p) return &block;
    return nullptr;
  }
};

void* core_malloc(std::size_t size, H5FD_file_image_op_t, void* udata) {
  auto* b = static_cast<CoreBuffer*>(udata);
  void* p = std::malloc(size);
  if (p) {
    b->live.emplace_back(p, size);
    b->mem = p;
    b->size = size;
  }
  return p;
}
void* core_memcpy(void* dest, const void* src, std::size_t size, H5FD_file_image_op_t, void*) {
  return std::memcpy(dest, src, size);
}
void* core_realloc(void* ptr, std::size_t size, H5FD_file_image_op_t, void* udata) {
  auto* b = static_cast<CoreBuffer*>(udata);
  void* x = std::realloc(ptr, size);
  if (x) {
    if (auto* block = ptr ? b->find(ptr) : nullptr) *block = {x, size};
    else b->live.emplace_back(x, size);
    b->mem = x;
    b->size = size;
  }
  return x;
}
herr_t core_free(void* ptr, H5FD_file_image_op_t op, void* udata) {
  auto* b = static_cast<CoreBuffer*>(udata);
  auto* block = b->find(ptr);
  if (op == H5FD_FILE_IMAGE_OP_FILE_CLOSE && block) {  // kept for the caller; freed with b
    b->mem = ptr;
    b->size = block->second;
    return 0;
  }
  if (block) {
    *block = b->live.back();
    b->live.pop_back();
  }
  if (ptr == b->mem) {
    b->mem = nullptr;
    b->size = 0;
  }
  std::free(ptr);
  return 0;
}
// The property list and the driver share the one CoreBuffer (it outlives both).
void* core_udata_copy(void* udata) { return udata; }
herr_t core_udata_free(void*) { return 0; }

std::uint64_t le64(const unsigned char* p) {
  std::uint64_t v = 0;
  for (int k = 7; k >= 0; --k) v = (v << 8) | p[k];
  return v;
}

// The end of the file (base address + end-of-file address) that the
// superblock at the start of `image` records, or 0 if it cannot be read.
// Written at the file's close, so it is the closed file's size.
std::uint64_t superblock_eoa(const unsigned char* image, std::size_t size) {
  static const unsigned char signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  if (size < 48 || std::memcmp(image, signature, 8) != 0) return 0;
  const unsigned version = image[8];
  // byte offsets of (size of offsets, base address, end-of-file address) per version
  std::size_t width, base, eof;
  if (version == 0) { width = 13; base = 24; eof = 40; }
  else if (version == 1) { width = 13; base = 28; eof = 44; }
  else if (version == 2 || version == 3) { width = 9; base = 12; eof = 28; }
  else return 0;
  if (image[width] != 8) return 0;
  return le64(image + base) + le64(image + eof);
}

constexpr std::size_t kCoreIncrement = 4096;      // the driver's buffer grows by this: it holds metadata only
// All metadata of a snapshot in one block at the start, before the datasets.
// Measured: 6.5 kB for 17 datasets (380 B each); the unused rest of the
// block is a hole in the file. 2 kB (HDF5's default) for the index.
hsize_t meta_block_size(std::size_t datasets) { return 4096 + 1024 * static_cast<hsize_t>(datasets); }
constexpr std::size_t kBlockRows = 8192;          // rows per block of the direct writes

// Builds an HDF5 file in memory (the core driver, no backing store):
// `fill(file, h5)` writes the content, then the file is closed. On return
// `buf` holds the driver's buffer: every byte HDF5 wrote lies in its first
// buf.size bytes, and bytes HDF5 did not write read as zeros. Returns the
// closed file's size, which may exceed buf.size (space HDF5 allocated but
// did not write). HDF5 never meets an I/O error this way (HDF5 1.10 crashes
// at exit on a file whose close failed on a full disk).
template <class Fill>
std::uint64_t build_in_memory(const std::string& path, CoreBuffer& buf, hsize_t meta_block, Fill fill) {
  const H5Ops h5(path);
  H5Handle fapl(h5.check_id(H5Pcreate(H5P_FILE_ACCESS), "cannot create file access properties"), H5Pclose);
  h5.check(H5Pset_fapl_core(fapl.get(), kCoreIncrement, 0), "cannot select the in-memory driver");
  h5.check(H5Pset_meta_block_size(fapl.get(), meta_block), "cannot set the metadata block size");
  H5FD_file_image_callbacks_t cb{core_malloc, core_memcpy, core_realloc, core_free,
                                 core_udata_copy, core_udata_free, &buf};
  h5.check(H5Pset_file_image_callbacks(fapl.get(), &cb), "cannot set the in-memory driver's callbacks");
  H5Handle fcpl(h5.check_id(H5Pcreate(H5P_FILE_CREATE), "cannot create file creation properties"), H5Pclose);
  h5.check(H5Pset_obj_track_times(fcpl.get(), 0), "cannot switch time stamps off");
  H5Handle f(h5.check_id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), "cannot create the file in memory"),
             H5Fclose);
  fill(f.get(), h5);
  h5.check(H5Fclose(f.release()), "cannot close the file in memory");
  const std::uint64_t size = buf.mem ? superblock_eoa(static_cast<const unsigned char*>(buf.mem), buf.size) : 0;
  if (size == 0) h5.fail("cannot read the size of the file in memory");
  return size;
}

// Writes the file built in memory: the buffer's bytes, the rest zeros, under
// a temporary name renamed over `path` (not fsync'ed: a kill cannot tear a
// renamed file, and a sync per snapshot would cost more than the snapshot;
// checkpoints are synced).
void write_image(const std::string& path, const CoreBuffer& buf, std::uint64_t size) {
  TempFile tmp(path);
  const std::size_t head = static_cast<std::size_t>(std::min<std::uint64_t>(size, buf.size));
  if (const int err = tmp.write_at(buf.mem, head, 0)) tmp.fail("writing", err);
  if (head < size) tmp.resize(size);
  tmp.commit();
}

template <class Fill>
void write_h5_atomic(const std::string& path, Fill fill) {
  CoreBuffer buf;
  const std::uint64_t size = build_in_memory(path, buf, 2048, fill);
  write_image(path, buf, size);
}

bool snapshot_file_name(const std::string& name, long& seq) {
  if (name.size() < 9 || name.compare(name.size() - 3, 3, ".h5") != 0) return false;
  const std::string digits = name.substr(0, name.size() - 3);
  if (digits.find_first_not_of("0123456789") != std::string::npos) return false;
  seq = std::stol(digits);
  return true;
}

}  // namespace

std::string check_snapshot_files(const std::string& dir, const std::string& name,
                                 const std::vector<XdmfSnapshot>& entries) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::filesystem::path folder = std::filesystem::path(dir) / (name + "_snapshots");
  std::size_t missing = 0;
  std::string first_missing, different;
  for (const auto& e : entries) {
    const std::string path = (folder / (e.group + ".h5")).string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      if (missing++ == 0) first_missing = path;
      continue;
    }
    if (!different.empty()) continue;
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) {
      different = "snapshot " + path + " is not a readable HDF5 file";
      continue;
    }
    H5Handle file(f, H5Fclose);
    auto read = [&](const char* attr, hid_t type, void* out) {
      if (H5Aexists(f, attr) <= 0) return false;
      H5Handle a(H5Aopen(f, attr, H5P_DEFAULT), H5Aclose);
      return a.get() >= 0 && H5Aread(a.get(), type, out) >= 0;
    };
    double time = 0;
    long long particles = 0;
    if (!read("time", H5T_NATIVE_DOUBLE, &time) || !read("particles", H5T_NATIVE_LLONG, &particles)) {
      different = "snapshot " + path + " has no time or particle count: it is not a sphlua snapshot";
      continue;
    }
    if (time != e.time || particles != e.particles) {
      different = fmt::format("snapshot {} holds t = {:g} s and {} particles where the checkpoint lists t = {:g} s and "
                              "{} particles (another run wrote it)",
                              path, time, particles, e.time, e.particles);
      continue;
    }
    for (const auto& fld : e.fields)
      if (H5Lexists(f, fld.name.c_str(), H5P_DEFAULT) <= 0) {
        different = "snapshot " + path + " has no field '" + fld.name + "' (another run wrote it)";
        break;
      }
  }
  if (missing > 0)
    return fmt::format("{} of the {} snapshots it lists are missing (the first: {})", missing, entries.size(),
                       first_missing);
  return different;
}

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
  write(step, time, n, specs,
        [&](std::size_t k, std::size_t first, std::size_t count, double* out) {
          const std::size_t c = static_cast<std::size_t>(fields[k].components);
          std::memcpy(out, fields[k].data.data() + first * c, count * c * sizeof(double));
        },
        series);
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
  const std::size_t rows = static_cast<std::size_t>(n);
  // Dataset k < fields.size() is field k; the last one is position3 (x padded).
  const std::size_t nsets = fields.size() + 1;
  std::size_t xk = 0;
  int widest = 3;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (fields[k].name == "x") xk = k;
    widest = std::max(widest, fields[k].components);
  }
  auto cols = [&](std::size_t k) { return static_cast<std::size_t>(k < fields.size() ? fields[k].components : 3); };
  // Rows [first, first + count) of dataset k, in `block` (room for
  // kBlockRows x (widest + dim) values).
  auto produce = [&](std::size_t k, std::size_t first, std::size_t count, double* block) -> const double* {
    if (k < fields.size()) {
      fill(k, first, count, block);
      return block;
    }
    if (dim_ == 3) {
      fill(xk, first, count, block);
      return block;
    }
    double* x = block + count * 3;
    fill(xk, first, count, x);
    for (std::size_t i = 0; i < count; ++i)
      for (int c = 0; c < 3; ++c) block[i * 3 + c] = c < dim_ ? x[i * dim_ + c] : 0.0;
    return block;
  };
  const std::size_t block_values = kBlockRows * static_cast<std::size_t>(widest + dim_);
  blocks_.resize(static_cast<std::size_t>(std::max(1, threads())));
  for (auto& b : blocks_)
    if (b.size() < block_values) b.assign(block_values, 0.0);

  // The metadata, and the datasets' places in the file. `direct`: HDF5
  // allocates the datasets but does not write them; else it writes them too.
  std::vector<std::uint64_t> offset(nsets, 0);
  auto content = [&](bool direct) {
    return [&, direct](hid_t file, const H5Ops& h5) {
      const long long step_ll = step, n_ll = n;
      h5.attribute(file, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, time, "/");
      h5.attribute(file, "step", H5T_STD_I64LE, H5T_NATIVE_LLONG, step_ll, "/");
      h5.attribute(file, "particles", H5T_STD_I64LE, H5T_NATIVE_LLONG, n_ll, "/");
      h5.attribute(file, "dim", H5T_STD_I32LE, H5T_NATIVE_INT, dim_, "/");
      for (std::size_t k = 0; k < nsets; ++k) {
        const std::string name = k < fields.size() ? fields[k].name : "position3";
        H5Handle ds = h5.snapshot_dataset(file, name, rows, cols(k), "/" + name);
        offset[k] = rows > 0 ? static_cast<std::uint64_t>(H5Dget_offset(ds.get())) : 0;
        if (rows > 0 && offset[k] == static_cast<std::uint64_t>(HADDR_UNDEF)) h5.fail("no space allocated for /" + name);
        if (!direct)
          for (std::size_t first = 0; first < rows; first += kBlockRows) {
            const std::size_t count = std::min(kBlockRows, rows - first);
            h5.write_rows(ds.get(), produce(k, first, count, blocks_[0].data()), first, count, cols(k), "/" + name);
          }
      }
    };
  };
  CoreBuffer buf;
  std::uint64_t size = build_in_memory(path, buf, meta_block_size(nsets), content(direct_));
  // The direct writes are valid if HDF5 wrote nothing where the datasets
  // lie: all of its writes (the buffer) end before the first of them.
  bool direct = direct_;
  for (std::size_t k = 0; direct && rows > 0 && k < nsets; ++k)
    direct = offset[k] >= buf.size && offset[k] + rows * cols(k) * sizeof(double) <= size;
  if (direct_ && !direct) {  // not seen with HDF5 1.10: metadata placed after a dataset
    CoreBuffer again;
    size = build_in_memory(path, again, meta_block_size(nsets), content(false));
    write_image(path, again, size);
  } else if (!direct) {
    write_image(path, buf, size);
  } else {
    // The datasets in blocks, on the engine's threads: each thread fills
    // a block and writes it at its place (pwrite), never the whole field.
    TempFile tmp(path);
    if (const int err = tmp.write_at(buf.mem, buf.size, 0)) tmp.fail("writing", err);
    std::vector<std::pair<std::size_t, std::size_t>> tasks;  // (dataset, first row)
    for (std::size_t k = 0; k < nsets; ++k)
      for (std::size_t first = 0; first < rows; first += kBlockRows) tasks.emplace_back(k, first);
    std::atomic<int> failed{0};
    const long ntasks = static_cast<long>(tasks.size());
#pragma omp parallel for schedule(dynamic, 1)
    for (long t = 0; t < ntasks; ++t) {
      if (failed.load(std::memory_order_relaxed)) continue;
      const auto [k, first] = tasks[static_cast<std::size_t>(t)];
      const std::size_t count = std::min(kBlockRows, rows - first);
      const double* data = produce(k, first, count, blocks_[static_cast<std::size_t>(thread_index())].data());
      const std::size_t c = cols(k);
      if (const int err = tmp.write_at(data, count * c * sizeof(double), offset[k] + first * c * sizeof(double))) {
        int none = 0;
        failed.compare_exchange_strong(none, err);
      }
    }
    if (const int err = failed.load()) tmp.fail("writing", err);
    tmp.resize(size);
    tmp.commit();
    ++direct_writes_;
  }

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
