#include "io/temp_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace sphlua {

TempFile::TempFile(std::string path) : path_(std::move(path)) {
  // The pid keeps two processes writing the same output from sharing a temp file.
  tmp_ = path_ + ".tmp." + std::to_string(::getpid());
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const int err = errno;
    throw std::runtime_error("cannot write " + path_ + ": cannot create " + tmp_ + " (" + std::strerror(err) + ")");
  }
}

TempFile::~TempFile() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(tmp_.c_str());
  }
}

int TempFile::write_at(const void* data, std::size_t bytes, std::uint64_t offset) noexcept {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t w = ::pwrite(fd_, p, bytes, static_cast<off_t>(offset));
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return w < 0 ? errno : ENOSPC;
    p += w;
    bytes -= static_cast<std::size_t>(w);
    offset += static_cast<std::uint64_t>(w);
  }
  return 0;
}

void TempFile::resize(std::uint64_t size) {
  if (::ftruncate(fd_, static_cast<off_t>(size)) != 0) fail("sizing", errno);
}

void TempFile::commit() {
  const int fd = fd_;
  fd_ = -1;  // closed below whatever happens
  if (::close(fd) != 0) fail("closing", errno);
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) fail("renaming", errno);
}

void TempFile::fail(const std::string& what, int err) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(tmp_.c_str());
  throw std::runtime_error("cannot write " + path_ + ": " + what + " " + tmp_ + " failed (" + std::strerror(err) + ")");
}

}  // namespace sphlua
