// A file written under a temporary name in its directory and renamed over
// its path only when complete (commit()): a reader, a kill or a full disk
// sees the old file or the new one, never a torn one. Unlike
// write_file_durable() it takes positional writes, from several threads at
// once, so that a file can be written from pieces that are produced in
// parallel and never assembled in memory (io/snapshot_writer.cpp).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace sphlua {

class TempFile {
 public:
  // Creates `<path>.tmp.<pid>`; std::runtime_error naming path and reason.
  explicit TempFile(std::string path);
  // Removes the temporary file unless commit() succeeded.
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  // Writes `bytes` at `offset`; 0 or the errno of the failure. Thread-safe
  // and noexcept, for use inside parallel regions: report with fail().
  int write_at(const void* data, std::size_t bytes, std::uint64_t offset) noexcept;
  // Sets the size (a hole reads as zeros); throws like fail().
  void resize(std::uint64_t size);
  // Closes and renames over the path; throws like fail().
  void commit();
  // Removes the temporary and throws std::runtime_error
  // "cannot write <path>: <what> <tmp> failed (<strerror(err)>)".
  [[noreturn]] void fail(const std::string& what, int err);

 private:
  std::string path_, tmp_;
  int fd_ = -1;
};

}  // namespace sphlua
