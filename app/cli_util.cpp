#include "cli_util.h"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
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

std::string resolve_input(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::exists(path) || fs::path(path).is_absolute()) return path;
  const fs::path in_tree = fs::path(TANDEM_SOURCE_DIR) / path;
  return fs::exists(in_tree) ? in_tree.string() : path;
}

CLI::Validator input_file() {
  return CLI::Validator(
      [](std::string& value) {
        value = resolve_input(value);
        return std::string();
      },
      "", "input file");
}

Config load_cli_config(const std::string& path) {
  Config cfg = load_config(resolve_input(path), overrides());
  cfg.locomotion.policy = resolve_input(cfg.locomotion.policy);
  return cfg;
}

void emit_json(const std::string& text, const std::string& out) {
  if (out.empty()) return;
  if (out == "-") {
    std::printf("%s\n", text.c_str());
  } else {
    write_text(out, text + "\n");
    std::printf("wrote %s\n", out.c_str());
  }
}

CLI::Option* add_json_option(CLI::App* cmd, std::string& out) {
  return cmd->add_option("--json", out, "write the results as JSON to FILE (stdout when FILE is omitted or '-')")
      ->expected(0, 1)
      ->default_str("-")
      ->type_name("[FILE]");
}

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
