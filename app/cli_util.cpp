#include "cli_util.h"

#include <fmt/format.h>

#include <fstream>

#include "core/error.h"

namespace tandem::cli {

namespace {
std::vector<std::string>& overrides() {
  static std::vector<std::string> o;
  return o;
}
}  // namespace

void set_config_overrides(std::vector<std::string> o) { overrides() = std::move(o); }

Config load_cli_config(const std::string& path) { return load_config(path, overrides()); }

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
