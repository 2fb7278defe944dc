#pragma once
// Checked file writes: every write of tandem's outputs (checkpoints, frozen actors, figures, reports) goes through
// here, so that a full disk or a bad path is a UserError naming the file, never a silently short file.
#include <cstddef>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>

namespace tandem {

/// Writes `bytes` to `path` through `path + ".tmp"` (written, fsynced, closed, then renamed onto `path`, which thus
/// holds the old content or the new, never a part), removing the temporary file on any failure. An existing path
/// that is not a regular file (a symlink such as /dev/stdout, a device such as /dev/full, a FIFO) is written in
/// place. A failure is a UserError "cannot write '<path>': <strerror(errno)>".
void write_file_atomic(const std::string& path, std::string_view bytes);
/// As above with the bytes that `fill` writes to the stream it is given (a failed stream is a UserError too).
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& fill);

/// Appends `bytes` to the file at `path` (created when missing), for logs that grow row by row; a failure is a
/// UserError "cannot write '<path>': <strerror(errno)>" (what was appended before it stays).
void append_to_file(const std::string& path, std::string_view bytes);

/// What a file read from the user may be: at most `max_bytes`, and a `kind` that error messages name.
struct FileLimit {
  std::size_t max_bytes;
  const char* kind;
};
// Safety bounds on the size of what tandem reads, far above any file it writes (the shipped configs are 20 kB,
// checkpoints 1.4 MB, frozen policies 0.2 MB), so that a wrong path (a huge file, a device behind a link) fails
// before a large allocation.
inline constexpr FileLimit kYamlFile{std::size_t{4} << 20, "a YAML config or scenario"};
inline constexpr FileLimit kCheckpointFile{std::size_t{1} << 30, "a checkpoint (.pt)"};
inline constexpr FileLimit kMlpFile{std::size_t{64} << 20, "a frozen policy (.mlp)"};
inline constexpr FileLimit kReplayFile{std::size_t{1} << 30, "a replay (replay.json)"};
inline constexpr FileLimit kMjcfFile{std::size_t{64} << 20, "a MuJoCo world (world.xml)"};
inline constexpr FileLimit kLogFile{std::size_t{256} << 20, "a log (log.csv, a deploy record)"};
inline constexpr FileLimit kJsonFile{std::size_t{16} << 20, "a run record (.json)"};
inline constexpr FileLimit kAnyFile{std::size_t{1} << 30, "a file tandem reads"};

/// Why `path` cannot be read as a user's file: "" when it is, after symbolic links, a regular file of at most
/// `limit.max_bytes`; else the cause, e.g. "is a FIFO, not a regular file" or "is a symbolic link loop". Looks at
/// the path only (stat), so a FIFO or a device is never opened.
std::string user_file_problem(const std::string& path, FileLimit limit);
/// The bytes of the user's file at `path`: refused before any read unless user_file_problem is "", then read
/// without blocking and never beyond `limit.max_bytes` (a file that grows meanwhile is refused too). A failure is
/// a UserError "cannot read '<path>': <cause>".
std::string read_user_file(const std::string& path, FileLimit limit);
/// read_user_file(path, kAnyFile), for the files tandem itself wrote.
std::string read_file(const std::string& path);

/// An input path as the user named it when anything is there (a file, a dangling link, a link loop, a name too
/// long to look up: its loader then reads or refuses it, naming it), else the same relative path inside `tree`
/// when it exists there, else as given. Never throws.
std::string resolve_input_path(const std::string& path, const std::string& tree);

/// What is at a user's path, after symbolic links: nothing, a directory, or something else.
enum class PathKind { kMissing, kDirectory, kOther };
/// The kind of `path`; a path that cannot be resolved (a symbolic link loop, a name too long, a component that
/// is not a directory, no permission) is a UserError "'<path>': <cause>" prefixed by `what` (e.g. "--out").
PathKind path_kind(const std::string& path, const std::string& what);

}  // namespace tandem
