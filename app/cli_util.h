#pragma once
// Small file helpers shared by the command line's translation units.
#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "core/config.h"

namespace tandem::cli {

/// An input file as the user named it when it exists there, else the same relative path inside the source tree
/// the binary was built from (configs, scenarios and models then resolve from any working directory), else as
/// given (its loader then names it in the error). Outputs are never resolved: they go where the user is.
std::string resolve_input(const std::string& path);
/// A CLI11 transform applying resolve_input to an option's value.
CLI::Validator input_file();

/// The `--set key=value` overrides of this invocation (set once by main), applied by load_cli_config.
void set_config_overrides(std::vector<std::string> overrides);
/// load_config(path) with this invocation's --set overrides.
Config load_cli_config(const std::string& path);

/// Writes `text` to `path`, creating its directory; a failure is a UserError naming the path.
void write_text(const std::filesystem::path& path, const std::string& text);
/// Creates `dir` and its parents; a failure is a UserError naming it.
void make_dir(const std::filesystem::path& dir);
/// Writes `text` (JSON) where a `--json [FILE]` option asks: nowhere when `out` is empty, to stdout when it is
/// "-", else to the file (and says so on stdout).
void emit_json(const std::string& text, const std::string& out);
/// Adds the `--json [FILE]` option every verb shares: FILE omitted or '-' means stdout.
CLI::Option* add_json_option(CLI::App* cmd, std::string& out);
/// Seconds since `t0`.
inline double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace tandem::cli
