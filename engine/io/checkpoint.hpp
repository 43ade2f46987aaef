// Checkpoint files: a small, self-checking binary archive of named records.
// No HDF5 here: the reader is the part a fuzzer attacks (tests/fuzz), and a
// hand-written, bounds-checked parser of a flat format is easy to harden.
//
// Layout (all integers little-endian):
//   "SPHLUACK"            8 bytes magic
//   u32 format            kCheckpointFormat
//   u64 payload_size
//   u64 fnv1a64(payload)  detects truncation and bit rot
//   payload               records: u32 name_len, name, u64 data_len, data
// Record data are raw little-endian values (the engine writes and reads them
// on the same kind of machine: checkpoints are for continuing a run, not for
// archiving).
#pragma once
#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace sphlua {

// 2: no per-pair forces (the work pass recomputes them), v_work per particle,
// contact activity per pair slot.
inline constexpr std::uint32_t kCheckpointFormat = 2;

// What refused a checkpoint: Mismatch = a valid checkpoint of another deck,
// parameter set, version or scene; Corrupt = not a readable checkpoint;
// Output = the output it continues is not where the restart writes (its
// snapshots are missing or are another run's).
struct CheckpointError : std::runtime_error {
  enum class Kind { Mismatch, Corrupt, Output };
  CheckpointError(Kind k, const std::string& what) : std::runtime_error(what), kind(k) {}
  Kind kind;
};

std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ull);
std::string hex64(std::uint64_t v);

class CheckpointWriter {
 public:
  void bytes(const std::string& name, const void* data, std::size_t n);
  void text(const std::string& name, const std::string& s) { bytes(name, s.data(), s.size()); }
  template <class T>
  void value(const std::string& name, const T& v) {
    static_assert(std::is_arithmetic_v<T>);
    bytes(name, &v, sizeof v);
  }
  template <class T>
  void array(const std::string& name, const std::vector<T>& v) {
    static_assert(std::is_arithmetic_v<T>);
    bytes(name, v.data(), v.size() * sizeof(T));
  }
  // Whole file: header + payload.
  std::string finish() const;

 private:
  std::string payload_;
};

class CheckpointReader {
 public:
  // Parses and verifies `file` (header, checksum, record framing); throws
  // CheckpointError(Corrupt) naming `source` on any defect.
  CheckpointReader(std::string file, std::string source);

  bool has(const std::string& name) const { return records_.count(name) > 0; }
  const std::string& bytes(const std::string& name) const;
  std::string text(const std::string& name) const { return bytes(name); }
  template <class T>
  T value(const std::string& name) const {
    static_assert(std::is_arithmetic_v<T>);
    const std::string& b = bytes(name);
    if (b.size() != sizeof(T)) corrupt("record '" + name + "' has the wrong size");
    T v;
    std::memcpy(&v, b.data(), sizeof v);
    return v;
  }
  // `expect` >= 0: the element count the caller needs.
  template <class T>
  std::vector<T> array(const std::string& name, long long expect = -1) const {
    static_assert(std::is_arithmetic_v<T>);
    const std::string& b = bytes(name);
    if (b.size() % sizeof(T) != 0) corrupt("record '" + name + "' is not a whole number of values");
    const std::size_t n = b.size() / sizeof(T);
    if (expect >= 0 && n != static_cast<std::size_t>(expect))
      corrupt("record '" + name + "' holds " + std::to_string(n) + " values, expected " + std::to_string(expect));
    std::vector<T> v(n);
    if (n) std::memcpy(v.data(), b.data(), b.size());
    return v;
  }
  [[noreturn]] void corrupt(const std::string& what) const;
  const std::string& source() const { return source_; }

 private:
  std::string file_, source_;
  std::map<std::string, std::string> records_;
};

// Reads a whole file; CheckpointError(Corrupt) if it cannot be read.
std::string read_checkpoint_file(const std::string& path);

// Writes `data` to a temporary name in the same directory and renames it
// over `path`: after a kill the path holds the old file or the new one, never
// a torn one. With `sync`, the file is fsync'ed before the rename and the
// directory after it, so that this holds after a power loss too. Throws
// std::runtime_error naming the path and errno's reason (disk full, permissions).
void write_file_durable(const std::string& path, std::string_view data, bool sync = true);

}  // namespace sphlua
