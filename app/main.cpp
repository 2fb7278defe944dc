// The tandem command line: a thin shell over the library. Each verb parses its flags, calls the library,
// prints a human table and, with --json, writes machine-readable results. Bad input exits with code 2.
// One app/<group>_verbs.cpp per verb group registers its verbs; main sets up, registers, parses, dispatches.
#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "bench_verbs.h"
#include "cli_util.h"
#include "core/error.h"
#include "core/text.h"
#include "deploy_verbs.h"
#include "eval_verbs.h"
#include "export_verbs.h"
#include "launch_verbs.h"
#include "render_verbs.h"
#include "report_verbs.h"
#include "train_verbs.h"
#include "world_verbs.h"

using namespace tandem;

namespace {

/// The command line as typed, for run records.
std::string command_line(int argc, char** argv) {
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  return command;
}

/// False for invocations that never run torch: --help anywhere, or the verbs check, world, terrain and plot.
bool needs_passive_omp(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return false;
    if (a == "--config" || a == "--set") {
      ++i;  // its value
      continue;
    }
    if (!a.empty() && a[0] != '-') return !(a == "check" || a == "world" || a == "terrain" || a == "plot");
  }
  return false;  // no verb: CLI11 prints the usage
}

/// The first word of the command line that is neither a global option nor its value: the verb as typed ("" when
/// there is none).
std::string typed_verb(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--config" || a == "--set") {
      ++i;  // its value
      continue;
    }
    if (!a.empty() && a[0] != '-') return a;
  }
  return "";
}

/// The verbs `tandem --help` lists, in its order.
std::vector<std::string> verb_names(CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) names.push_back(sub->get_name());
  return names;
}

/// Every verb, in the order `tandem --help` lists them.
void add_verbs(CLI::App& app, const cli::Invocation& inv, cli::VerbTable& verbs) {
  cli::add_check_verb(app, inv, verbs);
  cli::add_world_verb(app, inv, verbs);
  cli::add_terrain_verb(app, inv, verbs);
  cli::add_rollout_verb(app, inv, verbs);
  cli::add_render_verb(app, inv, verbs);
  cli::add_bench_verbs(app, inv, verbs);
  cli::add_train_verb(app, inv, verbs);
  cli::add_launch_verbs(app, inv, verbs);
  cli::add_eval_verb(app, inv, verbs);
  cli::add_export_verb(app, inv, verbs);
  cli::add_plan_verb(app, inv, verbs);
  cli::add_sysid_verb(app, inv, verbs);
  cli::add_plot_verb(app, inv, verbs);
  cli::add_report_verb(app, inv, verbs);
}

/// The first argument that is not UTF-8 text, refused: tandem records its command line, paths and names in
/// UTF-8 JSON, so a byte such as 0xFF in an --out name would fail only after the run had written its files.
void check_arguments_are_utf8(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (!is_utf8(argv[i]))
      throw UserError(
          fmt::format("argument {} ('{}') is not UTF-8 text: tandem records its arguments in UTF-8 "
                      "JSON (rename the file or directory)",
                      i, printable(argv[i])));
}

}  // namespace

int main(int argc, char** argv) {
  // libgomp (behind libtorch) reads OMP_WAIT_POLICY once, when it loads. Its default spin-waiting threads
  // starve the env worker threads between policy calls: measured 3,000 env steps/s and 7 s updates,
  // against 17,000 and 0.7 s with PASSIVE. So the process restarts itself once with PASSIVE set.
  // It cannot be changed after load, hence the re-exec; verbs that run no torch thread pool skip it (startup
  // of `tandem --help` or `check` is then one library load, not two).
  if (std::getenv("OMP_WAIT_POLICY") == nullptr && needs_passive_omp(argc, argv)) {
    setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    execv("/proc/self/exe", argv);
  }
  CLI::App app{"tandem: two quadrupeds carrying a bar through clutter (see README.md)"};
  app.option_defaults()->always_capture_default();  // --help shows every default
  app.require_subcommand(1);
  app.fallthrough();  // --config may come before or after the verb
  cli::Invocation inv;
  inv.command = command_line(argc, argv);
  inv.program = argv[0];
  app.add_option("--config", inv.config, "config file (the paper's parameters)")->transform(cli::input_file());
  std::vector<std::string> config_overrides;
  app.add_option("--set", config_overrides,
                 "override one config value, KEY=VALUE (dotted key, YAML value); repeatable");
  cli::VerbTable verbs;
  add_verbs(app, inv, verbs);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    const std::string verb = typed_verb(argc, argv);
    const std::vector<std::string> names = verb_names(app);
    if (!verb.empty() && std::find(names.begin(), names.end(), verb) == names.end()) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      std::fprintf(stderr, "tandem: error: unknown subcommand '%s'; the verbs are %s (tandem --help)\n", verb.c_str(),
                   list.c_str());
      return 2;
    }
    std::fprintf(stderr, "tandem: error: %s (tandem [VERB] --help lists the flags)\n", e.what());
    return 2;
  }
  cli::set_config_overrides(config_overrides);
  try {
    check_arguments_are_utf8(argc, argv);
    return verbs.dispatch();
  } catch (const UserError& e) {
    std::fprintf(stderr, "tandem: error: %s\n", printable(e.what()).c_str());
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path of the user's that the verbs' own checks missed: still the user's input, named by the message.
    std::fprintf(stderr, "tandem: error: %s\n", printable(e.what()).c_str());
    return 2;
  }
}
