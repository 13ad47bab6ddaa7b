#include "raekit/common/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace raekit {
namespace {

void write_all(int fd, std::string_view data, const std::filesystem::path& p) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(fmt::format("{}: write failed: {}", p.string(), std::strerror(errno)));
    }
    data.remove_prefix(static_cast<size_t>(n));
  }
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::random_device rd;
  const auto tmp = dir / fmt::format(".{}.tmp{:08x}", path.filename().string(), rd());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error(fmt::format("{}: cannot create: {}", tmp.string(), std::strerror(errno)));
  try {
    write_all(fd, content, tmp);
    if (::fsync(fd) != 0)
      throw std::runtime_error(fmt::format("{}: fsync failed: {}", tmp.string(), std::strerror(errno)));
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  ::close(fd);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error(fmt::format("{}: rename failed: {}", path.string(), std::strerror(e)));
  }
}

void append_line_durable(const std::filesystem::path& path, std::string_view line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error(fmt::format("{}: cannot open: {}", path.string(), std::strerror(errno)));
  std::string buf(line);
  buf.push_back('\n');
  // Where the line starts: a write cut short (a full disk: part of the line fits) is cut off
  // again, so the file never ends in half a line that a reader would have to guess about.
  const off_t start = ::lseek(fd, 0, SEEK_END);
  try {
    write_all(fd, buf, path);
    if (::fsync(fd) != 0)
      throw std::runtime_error(fmt::format("{}: fsync failed: {}", path.string(),
                                           std::strerror(errno)));
  } catch (...) {
    // Best effort: if even the truncation fails, readers still drop a partial last line.
    if (start >= 0 && ::ftruncate(fd, start) != 0) errno = 0;
    ::close(fd);
    throw;
  }
  ::close(fd);
}

}  // namespace raekit
