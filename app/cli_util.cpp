#include "cli_util.h"

#include <fmt/format.h>

#include <fstream>

#include "core/error.h"

namespace tandem::cli {

namespace fs = std::filesystem;

void write_text(const fs::path& path, const std::string& text) {
  if (path.has_parent_path()) make_dir(path.parent_path());
  std::ofstream out(path);
  if (!out) throw UserError(fmt::format("cannot write {}", path.string()));
  out << text;
}

void make_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UserError(fmt::format("cannot create directory {}: {}", dir.string(), ec.message()));
}

}  // namespace tandem::cli
