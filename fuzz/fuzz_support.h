#pragma once
// Shared by the libFuzzer harnesses of fuzz/: the readers' contract is that bad input throws tandem::UserError,
// so a harness catches exactly that and lets everything else (another exception, an abort, a sanitizer report,
// a hang, a huge allocation) reach libFuzzer as a crash.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "core/error.h"

namespace tandem::fuzz {

/// A file of this process for readers that take a path: in $TANDEM_FUZZ_SCRATCH (scripts/fuzz.sh makes one and
/// removes it), else /dev/shm (no disk I/O per run), else the temp directory.
inline std::string scratch_path(const std::string& name) {
  static const std::filesystem::path dir = [] {
    if (const char* d = std::getenv("TANDEM_FUZZ_SCRATCH"); d && *d) return std::filesystem::path(d);
    if (std::filesystem::is_directory("/dev/shm")) return std::filesystem::path("/dev/shm");
    return std::filesystem::temp_directory_path();
  }();
  return (dir / ("tandem-fuzz-" + std::to_string(::getpid()) + "-" + name)).string();
}

/// Writes `bytes` to `path`; a failure is the harness's own problem, so it aborts.
inline void write_bytes(const std::string& path, std::string_view bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  f.close();
  if (!f) {
    std::perror(("fuzz harness: cannot write " + path).c_str());
    std::abort();
  }
}

/// Whether $TANDEM_FUZZ_VERBOSE is set: then every read prints its outcome to stderr (to check the seeds).
inline bool verbose() {
  static const bool v = std::getenv("TANDEM_FUZZ_VERBOSE") != nullptr;
  return v;
}

/// Runs `f`, swallowing the UserError bad input is allowed to throw (and nothing else).
template <class F>
void expect_user_error_or_success(F&& f) {
  try {
    f();
    if (verbose()) std::fprintf(stderr, "fuzz harness: read\n");
  } catch (const UserError& e) {
    if (verbose()) std::fprintf(stderr, "fuzz harness: UserError: %s\n", e.what());
  }
}

}  // namespace tandem::fuzz
