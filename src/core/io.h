#pragma once
// Checked file writes: every write of tandem's outputs (checkpoints, frozen actors, figures, reports) goes through
// here, so that a full disk or a bad path is a UserError naming the file, never a silently short file.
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

/// The whole file at `path`; a file that cannot be opened or read is a UserError "cannot read '<path>': <cause>".
std::string read_file(const std::string& path);

}  // namespace tandem
