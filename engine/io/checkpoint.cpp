#include "io/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sphlua {

namespace {

constexpr char kMagic[8] = {'S', 'P', 'H', 'L', 'U', 'A', 'C', 'K'};
constexpr std::size_t kHeader = 8 + 4 + 8 + 8;

template <class T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof v);
  out.append(b, sizeof b);
}

template <class T>
T get(const std::string& in, std::size_t at) {
  T v;
  std::memcpy(&v, in.data() + at, sizeof v);
  return v;
}

}  // namespace

std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex64(std::uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

void CheckpointWriter::bytes(const std::string& name, const void* data, std::size_t n) {
  put<std::uint32_t>(payload_, static_cast<std::uint32_t>(name.size()));
  payload_ += name;
  put<std::uint64_t>(payload_, n);
  if (n) payload_.append(static_cast<const char*>(data), n);
}

std::string CheckpointWriter::finish() const {
  std::string out(kMagic, sizeof kMagic);
  put<std::uint32_t>(out, kCheckpointFormat);
  put<std::uint64_t>(out, payload_.size());
  put<std::uint64_t>(out, fnv1a64(payload_.data(), payload_.size()));
  return out + payload_;
}

CheckpointReader::CheckpointReader(std::string file, std::string source)
    : file_(std::move(file)), source_(std::move(source)) {
  if (file_.size() < kHeader || std::memcmp(file_.data(), kMagic, sizeof kMagic) != 0)
    corrupt("not a sphlua checkpoint (no SPHLUACK header)");
  const auto format = get<std::uint32_t>(file_, 8);
  if (format != kCheckpointFormat)
    throw CheckpointError(CheckpointError::Kind::Mismatch,
                          "checkpoint " + source_ + " has format " + std::to_string(format) + ", this sphlua reads format " +
                              std::to_string(kCheckpointFormat));
  const auto size = get<std::uint64_t>(file_, 12);
  if (size != file_.size() - kHeader)
    corrupt("payload of " + std::to_string(size) + " bytes announced, " + std::to_string(file_.size() - kHeader) +
            " present (truncated file?)");
  const auto sum = get<std::uint64_t>(file_, 20);
  if (sum != fnv1a64(file_.data() + kHeader, size)) corrupt("checksum mismatch (the file is damaged)");

  std::size_t at = kHeader;
  const std::size_t end = file_.size();
  while (at < end) {
    if (end - at < 4) corrupt("record header cut short");
    const auto name_len = get<std::uint32_t>(file_, at);
    at += 4;
    if (name_len == 0 || name_len > 256 || end - at < name_len) corrupt("bad record name length");
    std::string name = file_.substr(at, name_len);
    at += name_len;
    if (end - at < 8) corrupt("record '" + name + "' cut short");
    const auto len = get<std::uint64_t>(file_, at);
    at += 8;
    if (len > end - at) corrupt("record '" + name + "' runs past the end of the file");
    if (!records_.emplace(name, file_.substr(at, static_cast<std::size_t>(len))).second)
      corrupt("record '" + name + "' appears twice");
    at += static_cast<std::size_t>(len);
  }
  file_.clear();
  file_.shrink_to_fit();
}

const std::string& CheckpointReader::bytes(const std::string& name) const {
  auto it = records_.find(name);
  if (it == records_.end()) corrupt("record '" + name + "' is missing");
  return it->second;
}

void CheckpointReader::corrupt(const std::string& what) const {
  throw CheckpointError(CheckpointError::Kind::Corrupt, "checkpoint " + source_ + " is not usable: " + what);
}

std::string read_checkpoint_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw CheckpointError(CheckpointError::Kind::Corrupt, "checkpoint " + path + " is not a readable file");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in && !in.eof()) throw CheckpointError(CheckpointError::Kind::Corrupt, "cannot read checkpoint " + path);
  return s.str();
}

void write_file_durable(const std::string& path, std::string_view data, bool sync) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  auto fail = [&](const std::string& what, int err) {
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot write " + path + ": " + what + " (" + std::strerror(err) + ")");
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot create " + tmp, errno);
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t w = ::write(fd, data.data() + done, data.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      const int err = w < 0 ? errno : ENOSPC;
      ::close(fd);
      fail("writing " + tmp + " failed", err);
    }
    done += static_cast<std::size_t>(w);
  }
  if (sync && ::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail("fsync of " + tmp + " failed", err);
  }
  if (::close(fd) != 0) fail("closing " + tmp + " failed", errno);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("renaming " + tmp + " failed", errno);
  if (!sync) return;
  // The rename itself is durable only once the directory is synced.
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace sphlua
