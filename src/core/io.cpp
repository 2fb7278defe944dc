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

namespace {

/// The cause, in words, of a failed stat() of `path` with `err`: a dangling link and a link loop are told apart
/// from a missing file.
std::string stat_failure(const std::string& path, int err) {
  struct stat link {};
  if (err == ENOENT && ::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
    std::string target(4096, '\0');
    const ssize_t n = ::readlink(path.c_str(), target.data(), target.size());
    target.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    return fmt::format("is a dangling symbolic link (to '{}', which does not exist)", target);
  }
  if (err == ELOOP) return "is a symbolic link loop (too many levels of symbolic links)";
  if (err == ENAMETOOLONG) return "the name is too long (File name too long)";
  return std::strerror(err);
}

/// "is a FIFO, not a regular file" and so on for a mode that is not a regular file's ("" for one that is).
std::string kind_problem(mode_t mode) {
  if (S_ISREG(mode)) return "";
  if (S_ISDIR(mode)) return "is a directory, not a regular file";
  if (S_ISFIFO(mode)) return "is a FIFO (named pipe), not a regular file";
  if (S_ISCHR(mode)) return "is a character device, not a regular file";
  if (S_ISBLK(mode)) return "is a block device, not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

/// "4 MiB allowed for a YAML config or scenario".
std::string allowed(FileLimit limit) {
  const std::size_t mib = std::size_t{1} << 20;
  return limit.max_bytes % mib == 0 ? fmt::format("{} MiB allowed for {}", limit.max_bytes / mib, limit.kind)
                                    : fmt::format("{} bytes allowed for {}", limit.max_bytes, limit.kind);
}

std::string size_problem(std::size_t size, FileLimit limit) {
  if (size <= limit.max_bytes) return "";
  return fmt::format("is {} bytes, more than the {}", size, allowed(limit));
}

std::string stat_problem(const struct stat& st, FileLimit limit) {
  const std::string kind = kind_problem(st.st_mode);
  return kind.empty() ? size_problem(static_cast<std::size_t>(st.st_size), limit) : kind;
}

[[noreturn]] void read_failed(const std::string& path, const std::string& cause) {
  throw UserError(fmt::format("cannot read '{}': {}", path, cause));
}

/// Closes a descriptor when it goes out of scope.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string user_file_problem(const std::string& path, FileLimit limit) {
  if (path.empty()) return "no file named (an empty path)";
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return stat_failure(path, errno);
  return stat_problem(st, limit);
}

std::string read_user_file(const std::string& path, FileLimit limit) {
  // The path is looked at before it is opened (opening a device may have effects of its own), then the opened
  // file again (the path may have changed between the two). O_NONBLOCK: even a file that slipped through cannot
  // block the read (a FIFO opens at once, and reads that would wait fail with EAGAIN).
  if (const std::string problem = user_file_problem(path, limit); !problem.empty()) read_failed(path, problem);
  const Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC)};
  if (f.fd < 0) read_failed(path, stat_failure(path, errno));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) read_failed(path, std::strerror(errno));
  if (const std::string problem = stat_problem(st, limit); !problem.empty()) read_failed(path, problem);
  std::string bytes;
  bytes.reserve(static_cast<std::size_t>(st.st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(f.fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK))
      read_failed(path, "would block: it does not read as a regular file does");
    if (n < 0) read_failed(path, std::strerror(errno));
    if (n == 0) break;
    if (bytes.size() + static_cast<std::size_t>(n) > limit.max_bytes)
      read_failed(path, fmt::format("holds more than the {} (it grew while read)", allowed(limit)));
    bytes.append(buf, static_cast<std::size_t>(n));
  }
  return bytes;
}

std::string read_file(const std::string& path) { return read_user_file(path, kAnyFile); }

std::string resolve_input_path(const std::string& path, const std::string& tree) {
  const auto there = [](const std::string& p, bool or_unresolvable) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) == 0) return true;
    return or_unresolvable && errno != ENOENT && errno != ENOTDIR;
  };
  if (path.empty() || path.front() == '/' || there(path, true)) return path;
  const std::string in_tree = tree + "/" + path;
  return there(in_tree, false) ? in_tree : path;
}

PathKind path_kind(const std::string& path, const std::string& what) {
  const std::string prefix = what.empty() ? "" : what + " ";
  if (path.empty()) throw UserError(fmt::format("{}'': an empty path", prefix));
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) return S_ISDIR(st.st_mode) ? PathKind::kDirectory : PathKind::kOther;
  const int err = errno;
  struct stat link {};
  if (err == ENOENT && ::lstat(path.c_str(), &link) != 0) return PathKind::kMissing;
  throw UserError(fmt::format("{}'{}': {}", prefix, path, stat_failure(path, err)));
}

}  // namespace tandem
