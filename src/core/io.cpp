#include "core/io.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>

#include "core/error.h"

namespace tandem {
namespace {

[[noreturn]] void write_failed(const std::string& path, int err) {
  throw UserError(fmt::format("cannot write '{}': {}", path, std::strerror(err)));
}

/// Writes all of `bytes` to `fd`: 0, or the errno of the write that failed.
int write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return ENOSPC;  // a regular file accepts nothing only when it cannot grow
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

/// Writes `bytes` to the file at `path` opened with `flags` (O_WRONLY | O_CREAT | O_CLOEXEC and these).
void write_through(const std::string& path, std::string_view bytes, int flags) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | flags, 0666);
  if (fd < 0) write_failed(path, errno);
  int err = write_all(fd, bytes);
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) write_failed(path, err);
}

}  // namespace

void write_file_atomic(const std::string& path, std::string_view bytes) {
  struct stat st {};
  const bool exists = ::lstat(path.c_str(), &st) == 0;
  if (exists && !S_ISREG(st.st_mode)) return write_through(path, bytes, O_TRUNC);  // a device, a FIFO, a symlink
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) write_failed(path, errno);
  int err = write_all(fd, bytes);
  // The replaced file's permissions carry over (best effort: a file system without modes keeps its default).
  if (err == 0 && exists) (void)::fchmod(fd, st.st_mode & 07777);
  if (err == 0 && ::fsync(fd) != 0) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err == 0 && ::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
  if (err != 0) {
    ::unlink(tmp.c_str());
    write_failed(path, err);
  }
}

void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& fill) {
  std::ostringstream out(std::ios::out | std::ios::binary);
  fill(out);
  if (!out) throw UserError(fmt::format("cannot write '{}': the output stream failed", path));
  write_file_atomic(path, out.view());
}

void append_to_file(const std::string& path, std::string_view bytes) { write_through(path, bytes, O_APPEND); }

std::string read_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw UserError(fmt::format("cannot read '{}': {}", path, std::strerror(errno)));
  std::string bytes;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw UserError(fmt::format("cannot read '{}': {}", path, std::strerror(err)));
    }
    if (n == 0) break;
    bytes.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return bytes;
}

}  // namespace tandem
