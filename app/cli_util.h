#pragma once
// Helpers shared by the command line's translation units: input files, the config, outputs, the policies the
// verbs run, and the table of registered verbs that main dispatches on.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/config.h"
#include "env/scripted.h"
#include "eval/evaluate.h"
#include "rl/ppo.h"

namespace tandem::cli {

/// An input file as the user named it when it exists there, else the same relative path inside the source tree
/// the binary was built from (configs, scenarios and models then resolve from any working directory), else as
/// given (its loader then names it in the error). Outputs are never resolved: they go where the user is.
std::string resolve_input(const std::string& path);
/// A CLI11 transform applying resolve_input to an option's value.
CLI::Validator input_file();
/// A number flag's physical range: a finite number in [lo, hi] (CLI11's Range and PositiveNumber let NaN through).
CLI::Validator in_range(double lo, double hi);
/// (lo, hi]: a flag that must be strictly above lo, e.g. a duration or a length.
CLI::Validator above(double lo, double hi);
/// A seed: a whole number in [0, 2^31 - 1] (a negative seed is not wrapped to 2^64 - 1).
CLI::Validator seed_range();

/// The `--set key=value` overrides of this invocation (set once by main), applied by load_cli_config.
void set_config_overrides(std::vector<std::string> overrides);
/// Those overrides, for verbs that start tandem again (launch, sweep).
const std::vector<std::string>& config_overrides();
/// load_config(path) with this invocation's --set overrides.
Config load_cli_config(const std::string& path);

/// Writes `text` to `path`, creating its directory; a failure is a UserError naming the path.
void write_text(const std::filesystem::path& path, const std::string& text);
/// Creates `dir` and its parents; a failure is a UserError naming it.
void make_dir(const std::filesystem::path& dir);
/// The outputs a verb writes into its output directory, undone when the verb fails: constructed once every check
/// has passed (it creates the directory), each output named through file() before it is written. Unless commit()
/// was called, the destructor removes the files it named that were not there before and the directories it
/// created; it never removes what it found.
class OutputScope {
 public:
  explicit OutputScope(const std::filesystem::path& dir);
  ~OutputScope();
  OutputScope(const OutputScope&) = delete;
  OutputScope& operator=(const OutputScope&) = delete;
  /// `name` inside the directory, to be written by the caller.
  std::filesystem::path file(const std::string& name);
  /// The verb succeeded: keep everything.
  void commit() { committed_ = true; }

 private:
  std::filesystem::path dir_;
  std::vector<std::filesystem::path> created_dirs_, created_files_;
  bool committed_ = false;
};
/// Writes `text` (JSON) where a `--json [FILE]` option asks: nowhere when `out` is empty, to stdout when it is
/// "-", else to the file (and says so on stdout).
void emit_json(const std::string& text, const std::string& out);
/// Adds the `--json [FILE]` option every verb shares: FILE omitted or '-' means stdout.
CLI::Option* add_json_option(CLI::App* cmd, std::string& out);
/// Seconds since `t0`.
inline double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// A policy the verbs run: the scripted controller or a loaded checkpoint, behind one batched call.
struct LoadedPolicy {
  std::unique_ptr<Ppo> ppo;
  std::unique_ptr<ScriptedController> scripted;
  BatchPolicy fn;
};
/// The policy of `method` (scripted, ppo or mappo; the learned ones from checkpoint `path`, required); `L` > 0
/// is the bar length the scripted controller plans for (else the config's).
LoadedPolicy load_policy(const Config& cfg, const std::string& method, const std::string& path, double L);
/// One recorded rollout of `policy` (batch 1) on `source`, seeded `seed` (env/rollout.h's run_rollout); with
/// `route`, re-planned every route->replan_s of the episode as `tandem eval --route` does, its trial 0.
RolloutResult rollout_with(const Config& cfg, std::shared_ptr<const EpisodeSource> source, const LoadedPolicy& policy,
                           std::uint64_t seed, const std::optional<RouteGuide>& route = std::nullopt);

/// What every verb reads beside its own flags: the global options and the command line as typed.
struct Invocation {
  std::string config = "configs/paper.yaml";  ///< --config
  std::string command;                        ///< the command line as typed, for run records
  std::string program = "tandem";             ///< argv[0] as typed: the program of the commands launch records
};

/// The registered verbs: each (sub)command with what it runs when it is the one given.
class VerbTable {
 public:
  /// Runs `run` after parsing when `cmd` was given.
  void add(CLI::App* cmd, std::function<int()> run);
  /// The exit code of the verb given; 0 when it is none of the table's.
  int dispatch() const;

 private:
  std::vector<std::pair<CLI::App*, std::function<int()>>> verbs_;
};

}  // namespace tandem::cli
