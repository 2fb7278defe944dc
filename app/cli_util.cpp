#include "cli_util.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/error.h"
#include "core/io.h"
#include "train/trainer.h"

namespace tandem::cli {

namespace {
std::vector<std::string>& overrides() {
  static std::vector<std::string> o;
  return o;
}
}  // namespace

void set_config_overrides(std::vector<std::string> o) { overrides() = std::move(o); }
const std::vector<std::string>& config_overrides() { return overrides(); }

std::string resolve_input(const std::string& path) { return resolve_input_path(path, TANDEM_SOURCE_DIR); }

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
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) throw UserError("cannot write the JSON to stdout");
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
  write_file_atomic(path.string(), text);
}

void make_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UserError(fmt::format("cannot create directory {}: {}", dir.string(), ec.message()));
}

OutputScope::OutputScope(const fs::path& dir) : dir_(dir) {
  std::error_code ec;
  for (fs::path p = fs::absolute(dir, ec); !ec && !p.empty() && !fs::exists(fs::symlink_status(p, ec));
       p = p.parent_path()) {
    created_dirs_.insert(created_dirs_.begin(), p);
    if (p == p.parent_path()) break;
  }
  make_dir(dir);
}

OutputScope::~OutputScope() {
  if (committed_) return;
  std::error_code ec;
  for (const fs::path& f : created_files_) fs::remove(f, ec);
  for (auto it = created_dirs_.rbegin(); it != created_dirs_.rend(); ++it) fs::remove(*it, ec);  // when empty
}

fs::path OutputScope::file(const std::string& name) {
  const fs::path p = dir_ / name;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(p, ec))) created_files_.push_back(p);
  return p;
}

RolloutResult rollout_with(const Config& cfg, std::shared_ptr<const EpisodeSource> source, const LoadedPolicy& policy,
                           std::uint64_t seed, const std::optional<RouteGuide>& route) {
  const auto act = [&](const float* o) {
    std::array<float, 6> a{};
    policy.fn(o, a.data(), 1);
    return a;
  };
  if (!route) return run_rollout(cfg, std::move(source), act, seed, true);
  if (route->begin) route->begin(1);
  double last_plan = -std::numeric_limits<double>::infinity();
  const BeforeDecision replan = [&](CarryEnv& env) {
    if (!route->due(env.episode_time(), last_plan)) return;
    last_plan = env.episode_time();
    env.set_route(route->plan(0, env.world().object_pose(), env.next_waypoint()), route->lookahead);
  };
  return run_rollout(cfg, std::move(source), act, seed, true, replan);
}

LoadedPolicy load_policy(const Config& cfg, const std::string& method, const std::string& path, double L) {
  LoadedPolicy p;
  if (method == "scripted") {
    p.scripted = std::make_unique<ScriptedController>(cfg.scripted, ObsLayout::from_config(cfg.observation), cfg.action,
                                                      L > 0.0 ? L : cfg.system.L);
    const int dim = ObsLayout::from_config(cfg.observation).dim();
    p.fn = [c = p.scripted.get(), dim](const float* obs, float* act, int n) {
      for (int i = 0; i < n; ++i) {
        const auto a = c->act(obs + static_cast<std::size_t>(i) * dim);
        std::copy(a.begin(), a.end(), act + 6 * i);
      }
    };
    return p;
  }
  if (path.empty()) throw UserError("--policy FILE is required for --method " + method);
  const PolicySpec spec = carry_policy_spec(cfg, method);  // ppo or mappo
  PpoConfig pc = carry_ppo_config(cfg, method);
  pc.num_threads = 1;
  p.ppo = std::make_unique<Ppo>(pc, spec, 1, 0);
  p.ppo->load(path);
  p.fn = [q = p.ppo.get()](const float* obs, float* act, int n) { q->act_deterministic(obs, act, n); };
  return p;
}

void VerbTable::add(CLI::App* cmd, std::function<int()> run) { verbs_.emplace_back(cmd, std::move(run)); }

int VerbTable::dispatch() const {
  for (const auto& [cmd, run] : verbs_)
    if (*cmd) return run();
  return 0;
}

namespace {

CLI::Validator number_check(double lo, double hi, bool lo_open, bool whole, const std::string& name) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0.0;
        std::size_t used = 0;
        try {
          v = std::stod(text, &used);
        } catch (const std::exception&) {
          return "must be a number, got '" + text + "'";
        }
        if (used != text.size()) return "must be a number, got '" + text + "'";
        // std::stod also reads hexadecimal ("0x10" is 16, "0x1p3" is 8): flags are decimal, as config values.
        if (text.find_first_of("xX") != std::string::npos) return "must be a decimal number, got '" + text + "'";
        const std::string range = fmt::format("{}{}, {}]", lo_open ? "(" : "[", lo, hi);
        if (!std::isfinite(v)) return "must be a finite number in " + range + ", got " + text;
        if ((lo_open ? v <= lo : v < lo) || v > hi) return "must be in " + range + ", got " + text;
        if (whole && v != std::floor(v)) return "must be a whole number, got " + text;
        return "";
      },
      name);
}

}  // namespace

CLI::Validator in_range(double lo, double hi) {
  return number_check(lo, hi, false, false, fmt::format("in [{}, {}]", lo, hi));
}

CLI::Validator above(double lo, double hi) {
  return number_check(lo, hi, true, false, fmt::format("in ({}, {}]", lo, hi));
}

CLI::Validator seed_range() { return number_check(0, 2147483647, false, true, "in [0, 2147483647]"); }

}  // namespace tandem::cli
