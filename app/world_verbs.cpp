#include "world_verbs.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "config/config.h"
#include "core/text.h"
#include "env/episode_source.h"
#include "scenarios/scenario.h"
#include "sim/world.h"
#include "viz/figures.h"

namespace tandem::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

/// A bound's C++ expression as an interval: "Bound::closed(0.0, 10.0)" -> "[0.0, 10.0]"; anything else as is.
std::string interval_text(const std::string& bound) {
  const std::pair<const char*, const char*> forms[] = {
      {"Bound::closed(", "[]"}, {"Bound::left_open(", "(]"}, {"Bound::right_open(", "[)"}, {"Bound::open(", "()"}};
  for (const auto& [prefix, brackets] : forms)
    if (bound.rfind(prefix, 0) == 0 && bound.back() == ')')
      return brackets[0] + bound.substr(std::string(prefix).size(), bound.size() - std::string(prefix).size() - 1) +
             brackets[1];
  return bound;
}

/// `text` with each '|' escaped for a Markdown table cell.
std::string cell(const std::string& text) {
  std::string out;
  for (const char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

/// `tandem check --keys`: every key of a config file, one line each, from the section lists of the code.
int print_keys() {
  std::printf("| key | kind | range or choices | meaning |\n| --- | --- | --- | --- |\n");
  for (const auto& [section, keys] : config_keys())
    for (const ConfigKeyDoc& k : keys)
      std::printf("| `%s%s` | %s | %s | %s |\n", section.empty() ? "" : (section + ".").c_str(), k.name.c_str(),
                  k.kind.c_str(), cell(interval_text(k.bound)).c_str(), cell(k.doc).c_str());
  return 0;
}

int run_check(const std::string& config_path, const std::vector<std::string>& scenarios, bool keys) {
  if (keys) return print_keys();
  const Config cfg = load_cli_config(config_path);
  std::printf("%s: ok (L = %.2f m, N_C = %d, %d physics steps per %.0f Hz decision)\n", cfg.source.c_str(),
              cfg.system.L, cfg.terrain.N_C, cfg.sim.decimation(), cfg.sim.hl_rate_hz);
  for (const std::string& s : scenarios) {
    const Scenario sc = load_scenario(s);
    const auto problems = scenario_problems(cfg, sc);
    for (const std::string& p : problems) std::fprintf(stderr, "tandem: error: %s: %s\n", s.c_str(), p.c_str());
    if (!problems.empty()) return 2;
    const std::string relief = sc.relief.empty() ? "" : fmt::format(", {} relief slabs", sc.relief.size());
    std::printf("%s: ok (%s, %zu waypoints, %zu boxes, %zu moving%s)\n", s.c_str(), sc.name.c_str(),
                sc.waypoints.size(), sc.obstacles.size(), sc.moving_obstacles.size(), relief.c_str());
  }
  return 0;
}

int run_world(const std::string& config_path, const std::string& scenario_path, const std::string& out) {
  const Config cfg = load_cli_config(config_path);
  std::vector<Box> boxes;
  std::vector<Slab> relief;
  SE2 start;
  double bar_length = 0.0;
  if (!scenario_path.empty()) {
    const Scenario sc = load_scenario(scenario_path);
    boxes = sc.obstacles;
    for (const MovingBox& m : sc.moving_obstacles) boxes.push_back(m.at(0.0));
    relief = sc.relief;
    start = sc.start;
    bar_length = sc.bar_length.value_or(0.0);
  }
  WorldSpec spec = WorldSpec::from_sections(cfg.system, cfg.sim, cfg.locomotion, cfg.quadruped, bar_length);
  spec.relief = relief;
  write_text(out, export_world_mjcf(spec, boxes, start));
  std::printf("wrote %s (%zu boxes, %zu relief slabs%s; open with: mujoco-simulate %s, keyframe 'start')\n",
              out.c_str(), boxes.size(), relief.size(),
              relief.empty() || spec.locomotion.model == LocomotionFidelity::kFullBody
                  ? ""
                  : ", left out of the planar reduced-order world",
              out.c_str());
  return 0;
}

/// terrain.json: the run's terrain, its per-level rows and the path statistics.
json terrain_json(const Config& cfg, const CurriculumTerrain& ct, const PathStats& st, double build_s, double worst,
                  const json& levels) {
  return {{"config", cfg.source},
          {"seed", cfg.seed},
          {"levels", ct.levels},
          {"rows", ct.rows},
          {"sub_terrain_size", ct.sub_size},
          {"boxes", ct.terrain.boxes.size()},
          {"build_seconds", build_s},
          {"occupancy_worst_error", worst},
          {"per_level", levels},
          {"paths",
           {{"count", st.paths},
            {"free_points", st.free_points},
            {"edges", st.edges},
            {"min_length", st.min_length},
            {"max_length", st.max_length},
            {"mean_length", st.mean_length},
            {"min_clearance", st.min_clearance},
            {"passage_paths", st.passage_paths},
            {"bay_paths", st.bay_paths},
            {"narrow_gap_max", kNarrowGap},
            {"narrow_gap_fraction_upper", st.narrow_gap_fraction_upper}}},
          {"passages", ct.passages.size()},
          {"bays", ct.bays()},
          {"relief_patches",
           {{"mounds", ct.relief_mounds},
            {"ramp_ridges", ct.relief_ramp_ridges},
            {"stair_ridges", ct.relief_stair_ridges}}}};
}

int run_terrain(const std::string& config_path, const std::string& out_dir, int max_paths, bool want_json) {
  const Config cfg = load_cli_config(config_path);
  const auto t0 = std::chrono::steady_clock::now();
  const CurriculumSource source(cfg, cfg.seed);
  const double build_s = since(t0);
  const CurriculumTerrain& ct = source.curriculum();
  const PathLibrary& lib = source.paths();
  const PathStats& st = source.path_stats();
  make_dir(out_dir);
  const fs::path png = fs::path(out_dir) / "terrain.png", svg = fs::path(out_dir) / "terrain.svg";
  draw_terrain_figure(png.string(), ct, lib, max_paths);
  draw_terrain_figure(svg.string(), ct, lib, max_paths);

  std::printf("curriculum terrain: %d levels x %d rows of %.0f m, %zu boxes, built with %zu paths in %.2f s\n",
              ct.levels, ct.rows, ct.sub_size, ct.terrain.boxes.size(), lib.paths.size(), build_s);
  std::printf("%6s %10s %10s %8s %10s %12s\n", "level", "target", "measured", "paths", "gap [m]", "narrow gap %");
  json levels = json::array();
  double worst = 0.0;
  for (int l = 0; l < ct.levels; ++l) {
    const int n = static_cast<int>(lib.by_level[l].size());
    worst = std::max(worst, std::abs(ct.measured_occupancy[l] - ct.target_occupancy[l]));
    const double gap = ct.passage_gap(l);
    const double narrow = st.narrow_gap_fraction[l];
    if (l % std::max(1, ct.levels / 10) == 0 || l == ct.levels - 1)
      std::printf("%6d %10.4f %10.4f %8d %10.2f %12.1f\n", l, ct.target_occupancy[l], ct.measured_occupancy[l], n, gap,
                  100.0 * narrow);
    levels.push_back({{"level", l},
                      {"target_occupancy", ct.target_occupancy[l]},
                      {"measured_occupancy", ct.measured_occupancy[l]},
                      {"paths", n},
                      {"passage_gap", gap},
                      {"narrow_gap_fraction", narrow}});
  }
  std::printf(
      "worst occupancy error %.4f; %d free points, %d edges; path length %.2f..%.2f m (mean %.2f), "
      "min clearance %.3f m\n",
      worst, st.free_points, st.edges, st.min_length, st.max_length, st.mean_length, st.min_clearance);
  std::printf(
      "%zu passages, %d passage paths; paths crossing a gap <= %.1f m: %.1f %% over the upper half of the "
      "levels\n",
      ct.passages.size(), st.passage_paths, kNarrowGap, 100.0 * st.narrow_gap_fraction_upper);
  if (st.bay_paths > 0) std::printf("%d bays, %d of the passage paths end in one\n", ct.bays(), st.bay_paths);
  if (!ct.terrain.relief.empty())
    std::printf("relief patches: %d stair mounds, %d ramp ridges, %d stair ridges\n", ct.relief_mounds,
                ct.relief_ramp_ridges, ct.relief_stair_ridges);
  std::printf("wrote %s and %s\n", png.c_str(), svg.c_str());
  if (want_json) {
    const fs::path jp = fs::path(out_dir) / "terrain.json";
    write_text(jp, json_text(terrain_json(cfg, ct, st, build_s, worst, levels), 2) + "\n");
    std::printf("wrote %s\n", jp.c_str());
  }
  return 0;
}

}  // namespace

void add_check_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs) {
  auto* check = app.add_subcommand("check", "validate a config and scenario files");
  auto scenarios = std::make_shared<std::vector<std::string>>();
  check->add_option("scenarios", *scenarios, "scenario files to validate too")->transform(input_file());
  auto keys = std::make_shared<bool>(false);
  check->add_flag("--keys", *keys,
                  "list every config key with its kind, range and meaning (a Markdown table), and exit");
  verbs.add(check, [&inv, scenarios, keys] { return run_check(inv.config, *scenarios, *keys); });
}

void add_world_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs) {
  auto* world = app.add_subcommand("world", "write the MuJoCo world as MJCF");
  struct Flags {
    std::string scenario, out;
  };
  auto f = std::make_shared<Flags>();
  world->add_option("--scenario", f->scenario, "place this scenario's boxes and start pose")->transform(input_file());
  world->add_option("--export", f->out, "output .xml file")->required();
  verbs.add(world, [&inv, f] { return run_world(inv.config, f->scenario, f->out); });
}

void add_terrain_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs) {
  auto* terrain = app.add_subcommand("terrain", "generate the curriculum terrain and path library, draw them");
  struct Flags {
    std::string out = "out/terrain";
    int max_paths = 300;
    bool want_json = false;
  };
  auto f = std::make_shared<Flags>();
  terrain->add_option("--out", f->out, "output directory");
  terrain->add_option("--max-paths", f->max_paths, "paths drawn")->check(in_range(0, 100000));
  terrain->add_flag("--json", f->want_json, "also write terrain.json");
  verbs.add(terrain, [&inv, f] { return run_terrain(inv.config, f->out, f->max_paths, f->want_json); });
}

}  // namespace tandem::cli
