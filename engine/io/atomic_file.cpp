#include "io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace sphlua {

void write_text_atomic(const std::string& path, const std::string& text) {
  // The pid keeps two processes writing the same output from sharing a temp file.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  auto fail = [&](const std::string& what, int err) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path + ": " + what + " (" + std::strerror(err) + ")");
  };
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) fail("cannot create " + tmp, errno);
  const bool wrote = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int write_err = errno;
  const bool closed = std::fclose(f) == 0;  // also where a full disk shows up
  const int close_err = errno;
  if (!wrote) fail("writing " + tmp + " failed", write_err);
  if (!closed) fail("closing " + tmp + " failed", close_err);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("renaming " + tmp + " failed", errno);
}

}  // namespace sphlua
