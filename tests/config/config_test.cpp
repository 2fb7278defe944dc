#include "config/config.h"
#include "support/test_config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/error.h"
#include "support/files.h"

namespace tandem {
namespace {

const std::string kPaperPath = std::string(TANDEM_SOURCE_DIR) + "/configs/paper.yaml";

std::string paper_text() {
  std::ifstream in(kPaperPath);
  EXPECT_TRUE(in.good()) << "cannot read " << kPaperPath;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Splits `text` into lines (without their '\n').
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

/// Index (0-based) of the first line that, after its indentation, starts with `key:` and comes after the
/// line starting with `section:` (or at the top level when `section` is empty); -1 when there is none.
int find_key(const std::vector<std::string>& lines, const std::string& section, const std::string& key) {
  bool in_section = section.empty();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (!in_section) {
      if (l.rfind(section + ":", 0) == 0) in_section = true;
      continue;
    }
    const std::size_t start = l.find_first_not_of(' ');
    if (start == std::string::npos) continue;
    if (!section.empty() && start == 0) return -1;  // left the section
    if (section.empty() && start != 0) continue;    // top-level keys only
    if (l.compare(start, key.size() + 1, key + ":") == 0) return static_cast<int>(i);
  }
  return -1;
}

/// A paper.yaml text with one key's line replaced, and that key's 1-based line.
struct Edited {
  std::string text;
  int line = 0;
};

/// paper.yaml with `section.key`'s line replaced by `replacement` (indentation kept); `section` "" is the
/// top level.
Edited with_line(const std::string& section, const std::string& key, const std::string& replacement) {
  std::vector<std::string> lines = lines_of(paper_text());
  const int i = find_key(lines, section, key);
  EXPECT_GE(i, 0) << section << "." << key << " not found in paper.yaml";
  if (i < 0) return {join(lines), 0};
  const std::size_t indent = lines[i].find_first_not_of(' ');
  lines[i] = std::string(indent, ' ') + replacement;
  return {join(lines), i + 1};
}

/// A paper.yaml text without `section.key`'s line.
std::string without_line(const std::string& section, const std::string& key) {
  std::vector<std::string> lines = lines_of(paper_text());
  const int i = find_key(lines, section, key);
  EXPECT_GE(i, 0) << section << "." << key << " not found in paper.yaml";
  if (i >= 0) lines.erase(lines.begin() + i);
  return join(lines);
}

/// Loads `text` as "bad.yaml" and returns the UserError's message (a test failure when there is none).
std::string error_of(const std::string& text) {
  try {
    load_config_from_string(text, "bad.yaml");
  } catch (const UserError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no UserError";
  return "";
}

void expect_parts(const std::string& msg, const std::vector<std::string>& parts) {
  for (const std::string& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
}

std::string at(int line) { return "bad.yaml:" + std::to_string(line) + ":"; }

// ---- the paper's file -------------------------------------------------------------------------------------

TEST(Config, PaperFileHoldsTheAppendixValues) {
  const Config c = load_config(kPaperPath);
  EXPECT_EQ(c.source, kPaperPath);
  // System.
  EXPECT_EQ(c.system.L, 2.0);
  // Observation.
  EXPECT_EQ(c.observation.H, 4.0);
  EXPECT_EQ(c.observation.W, 6.0);
  EXPECT_EQ(c.observation.h_res, 0.3);
  // Terrain.
  EXPECT_EQ(c.terrain.N_C, 50);
  EXPECT_EQ(c.terrain.D_max, 0.1);
  EXPECT_EQ(c.terrain.H_obs, 1.0);
  EXPECT_EQ(c.terrain.s_min, 1.0);
  EXPECT_EQ(c.terrain.s_max, 1.5);
  // Paths.
  EXPECT_EQ(c.paths.n_p, 2000);
  EXPECT_EQ(c.paths.d_s_wp, 0.75);
  EXPECT_EQ(c.paths.N_P, 1500);
  EXPECT_EQ(c.paths.l_min, 5.0);
  EXPECT_EQ(c.paths.l_max, 12.0);
  EXPECT_EQ(c.paths.R_wp, 0.5);
  // Rewards: w_1 is +0.5 on purpose (the paper prints -0.5 for a term it calls a reward; see the file).
  EXPECT_EQ(c.rewards.w_1, 0.5);
  EXPECT_EQ(c.rewards.w_2, -0.5);
  EXPECT_EQ(c.rewards.w_3, -7.5);
  EXPECT_EQ(c.rewards.w_4, -0.2);
  EXPECT_EQ(c.rewards.w_5, -2.5);
  EXPECT_EQ(c.rewards.w_6, -0.1);
  EXPECT_EQ(c.rewards.w_7, -0.001);
  EXPECT_EQ(c.rewards.w_8, -0.0005);
  EXPECT_EQ(c.rewards.w_9, -0.1);
  EXPECT_EQ(c.rewards.alpha, 10.0);
  EXPECT_EQ(c.rewards.d_s_base, 0.6);
  EXPECT_EQ(c.rewards.d_s_obj, 0.2);
  EXPECT_EQ(c.rewards.delta, 2.0);
  EXPECT_EQ(c.rewards.beta, 15.0);
  EXPECT_EQ(c.rewards.T_stand, 10);
  EXPECT_EQ(c.rewards.tau, 0.15);
  // Terminations.
  EXPECT_EQ(c.terminations.gamma, 0.7);
  EXPECT_EQ(c.terminations.T_h, 0.15);
  // Action.
  EXPECT_EQ(c.action.v_min, -0.8);
  EXPECT_EQ(c.action.v_max, 0.8);
  // 20 Hz decisions over a 100 Hz physics step.
  EXPECT_EQ(c.sim.hl_rate_hz, 20.0);
  EXPECT_EQ(c.sim.decimation(), 5);
}

TEST(Config, PaperFileDocumentsTheW1SignFlip) {
  const std::string text = paper_text();
  EXPECT_NE(text.find("w_1 = -0.5"), std::string::npos) << "the comment explaining w_1's sign is gone";
}

TEST(Config, LoadFromStringMatchesLoadFromFile) {
  const Config a = load_config(kPaperPath);
  const Config b = load_config_from_string(paper_text(), "copy.yaml");
  EXPECT_EQ(b.source, "copy.yaml");
  EXPECT_EQ(a.paths.R_wp, b.paths.R_wp);
  EXPECT_EQ(a.rewards.contact_mode, b.rewards.contact_mode);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.num_envs, b.num_envs);
}

TEST(Config, EveryOverlayInTheRepositoryLoads) {
  // Each recipe the docs cite must stay loadable as the keys move; paper_results.yaml is the paper's table, not a
  // config.
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(testing::repo_path("configs"))) {
    if (entry.path().extension() != ".yaml" || entry.path().filename() == "paper_results.yaml") continue;
    EXPECT_NO_THROW(load_config(entry.path().string())) << entry.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 25);
}

TEST(Config, MissingFileIsAUserError) { EXPECT_THROW(load_config("/nonexistent/paper.yaml"), UserError); }

TEST(Config, TheHelpersEditTheRightLine) {
  const Edited e = with_line("paths", "R_wp", "R_wp: 0.7");
  EXPECT_EQ(lines_of(e.text)[e.line - 1], "  R_wp: 0.7");
  EXPECT_EQ(load_config_from_string(e.text, "ok.yaml").paths.R_wp, 0.7);
  // The paper's own file puts R_wp on the same line.
  EXPECT_EQ(lines_of(paper_text())[e.line - 1].rfind("  R_wp: 0.5", 0), 0u);
}

// ---- bad configs: one edited line of the paper's file -----------------------------------------------------

TEST(ConfigErrors, NegativeWaypointRadius) {
  const Edited e = with_line("paths", "R_wp", "R_wp: -1");
  ASSERT_GT(e.line, 0);
  const std::string msg = error_of(e.text);
  expect_parts(msg, {at(e.line), "paths.R_wp must be in [0.01, 10], got -1"});
  EXPECT_EQ(msg, at(e.line) + " paths.R_wp must be in [0.01, 10], got -1");
}

TEST(ConfigErrors, UnknownKeyInSection) {
  const Edited e = with_line("paths", "R_wp", "R_wp: 0.5\n  R_wpp: 0.5");
  expect_parts(error_of(e.text), {at(e.line + 1), "unknown key 'paths.R_wpp'"});
}

TEST(ConfigErrors, UnknownTopLevelKey) {
  const Edited e = with_line("", "num_threads", "num_threads: 2\ncolour: red");
  expect_parts(error_of(e.text), {at(e.line + 1), "unknown key 'colour'"});
}

TEST(ConfigErrors, RemovedRequiredKey) {
  const std::string text = without_line("paths", "R_wp");
  // Located at the paths map, i.e. its first key.
  const int first = find_key(lines_of(text), "paths", "n_p") + 1;
  ASSERT_GT(first, 0);
  expect_parts(error_of(text), {at(first), "paths.R_wp is required but missing"});
  expect_parts(error_of(without_line("", "seed")), {"seed is required but missing"});
  expect_parts(error_of(without_line("rewards", "contact_mode")), {"rewards.contact_mode is required but missing"});
}

TEST(ConfigErrors, DuplicateKey) {
  const Edited e = with_line("terrain", "N_C", "N_C: 50\n  N_C: 40");
  expect_parts(error_of(e.text), {at(e.line + 1), "duplicate key 'terrain.N_C'"});
}

TEST(ConfigErrors, BoxSidesOutOfOrder) {
  const Edited e = with_line("terrain", "s_min", "s_min: 1.6");
  const int s_max_line = find_key(lines_of(e.text), "terrain", "s_max") + 1;
  ASSERT_GT(s_max_line, 0);
  expect_parts(error_of(e.text), {at(s_max_line), "terrain.s_max must be >= s_min (1.6), got 1.5"});
}

TEST(ConfigErrors, ActionBoundsOutOfOrder) {
  for (const std::string v_min : {"0.8", "0.9"}) {
    const Edited e = with_line("action", "v_min", "v_min: " + v_min);
    const int v_max_line = find_key(lines_of(e.text), "action", "v_max") + 1;
    ASSERT_GT(v_max_line, 0);
    expect_parts(error_of(e.text), {at(v_max_line), "action.v_max must be > v_min (" + v_min + "), got 0.8"});
  }
}

TEST(ConfigErrors, HighLevelRateMustDivideThePhysicsRate) {
  const Edited e = with_line("sim", "hl_rate_hz", "hl_rate_hz: 30");
  expect_parts(error_of(e.text), {at(e.line), "sim.hl_rate_hz", "must divide the physics rate", "100", "got 30"});
  // Faster than the physics step: less than one physics step per decision.
  const Edited fast = with_line("sim", "hl_rate_hz", "hl_rate_hz: 200");
  expect_parts(error_of(fast.text), {at(fast.line), "sim.hl_rate_hz", "got 200"});
  // 50 Hz is 2 physics steps per decision.
  const Config c = load_config_from_string(with_line("sim", "hl_rate_hz", "hl_rate_hz: 50").text, "ok.yaml");
  EXPECT_EQ(c.sim.decimation(), 2);
}

TEST(ConfigErrors, BarMustBeLongerThanTheBases) {
  for (const std::string L : {"0.9", "0.5"}) {
    const Edited e = with_line("system", "L", "L: " + L);
    expect_parts(error_of(e.text), {at(e.line), "system.L must exceed base_length (0.9)", "got " + L});
  }
}

TEST(ConfigErrors, ContactModeChoice) {
  const Edited e = with_line("rewards", "contact_mode", "contact_mode: sometimes");
  expect_parts(error_of(e.text), {at(e.line), "rewards.contact_mode must be one of [count, force], got 'sometimes'"});
}

TEST(ConfigErrors, StringForAnInteger) {
  const Edited e = with_line("terrain", "N_C", "N_C: many");
  expect_parts(error_of(e.text), {at(e.line), "terrain.N_C must be an integer, got 'many'"});
  const Edited f = with_line("paths", "n_p", "n_p: 2000.5");
  expect_parts(error_of(f.text), {at(f.line), "paths.n_p must be an integer, got '2000.5'"});
}

TEST(ConfigErrors, StringForANumber) {
  const Edited e = with_line("rewards", "w_3", "w_3: abc");
  expect_parts(error_of(e.text), {at(e.line), "rewards.w_3 must be a number, got 'abc'"});
}

TEST(ConfigErrors, NonFiniteValues) {
  const Edited e = with_line("rewards", "w_1", "w_1: .nan");
  expect_parts(error_of(e.text), {at(e.line), "rewards.w_1 must be a finite number in [-10000, 10000], got .nan"});
  const Edited f = with_line("terrain", "H_obs", "H_obs: .inf");
  expect_parts(error_of(f.text), {at(f.line), "terrain.H_obs must be a finite number in [0.05, 5], got .inf"});
}

TEST(ConfigErrors, NestedNoiseKey) {
  const Edited e = with_line("observation", "height_outlier_prob", "height_outlier_prob: 1.5");
  expect_parts(error_of(e.text), {at(e.line), "observation.noise.height_outlier_prob must be in [0, 1], got 1.5"});
}

TEST(ConfigErrors, HeightMapExtent) {
  const Edited e = with_line("observation", "HxW", "HxW: [4.0]");
  expect_parts(error_of(e.text), {at(e.line), "observation.HxW must have 2 numbers, got 1"});
}

TEST(ConfigErrors, TightGoalsMustBeTighterThanTheWaypointsAndBeyondTheirReach) {
  Edited e = with_line("paths", "tight_goal_prob", "tight_goal_prob: 0.3");
  EXPECT_EQ(load_config_from_string(e.text, "ok.yaml").paths.tight_goal_prob, 0.3);
  std::string text = e.text;
  const std::string clearance = "tight_goal_clearance: 0.3 ";
  const std::string reach = "tight_goal_reach: 3.0 ";
  ASSERT_NE(text.find(clearance), std::string::npos);
  ASSERT_NE(text.find(reach), std::string::npos);
  std::string bad = text;
  bad.replace(bad.find(clearance), clearance.size(), "tight_goal_clearance: 0.75 ");
  expect_parts(error_of(bad),
               {"paths.tight_goal_clearance must be < d_s_wp = 0.75 with tight_goal_prob > 0, got 0.75"});
  bad = text;
  bad.replace(bad.find(reach), reach.size(), "tight_goal_reach: 1.0 ");
  expect_parts(error_of(bad), {"paths.tight_goal_reach must be > 2 R_wp = 1 with tight_goal_prob > 0, got 1"});
}

TEST(ConfigErrors, TheGoalYawTermNeedsTheGoalYawObserved) {
  const Edited e = with_line("rewards", "w_goal_yaw", "w_goal_yaw: -1.0");
  expect_parts(error_of(e.text), {at(e.line), "rewards.w_goal_yaw charges the yaw observation.goal_yaw asks for",
                                  "observation.goal_yaw.enabled", "got -1"});
}

TEST(ConfigErrors, TheTeachersGoalYawGateNeedsTheGoalYawObserved) {
  const Edited e = with_line("train", "teacher_goal_yaw_off", "teacher_goal_yaw_off: true");
  expect_parts(error_of(e.text), {at(e.line), "train.teacher_goal_yaw_off leaves the teachers off",
                                  "observation.goal_yaw.enabled", "got true"});
}

TEST(ConfigErrors, BayLanesNeedBaysInTheCurriculum) {
  const Edited e = with_line("paths", "bay_path_prob", "bay_path_prob: 0.2");
  expect_parts(error_of(e.text),
               {at(e.line), "paths.bay_path_prob draws a bay's lanes", "the curriculum holds no bay", "got 0.2"});
}

TEST(ConfigErrors, BayStartsNeedBayEpisodes) {
  const Edited e = with_line("paths", "bay_start_prob", "bay_start_prob: 0.5");
  expect_parts(error_of(e.text),
               {at(e.line), "paths.bay_start_prob starts bay episodes by their goal", "bay_path_prob is 0", "got 0.5"});
}

TEST(ConfigErrors, ABaysGoalLiesInsideTheShallowestBay) {
  const Edited e = with_line("terrain", "bay_goal_depth", "bay_goal_depth: [0.55, 1.7]");
  std::string text = e.text;
  const std::size_t at_prob = text.find("bay_prob: 0.0");
  ASSERT_NE(at_prob, std::string::npos);
  text.replace(at_prob, 13, "bay_prob: 0.5");  // the depths are checked where bays are drawn
  expect_parts(error_of(text), {at(e.line), "terrain.passages.bay_goal_depth must lie inside the shallowest bay",
                                "below bay_depth's 1.6", "got up to 1.7"});
}

TEST(ConfigErrors, TheGoalSafetyShrinkKeepsTheBasesRadiusNonNegative) {
  const Edited e = with_line("rewards", "goal_yaw_safety_shrink", "goal_yaw_safety_shrink: 0.7");
  expect_parts(error_of(e.text), {at(e.line), "rewards.goal_yaw_safety_shrink must be <= d_s_base (0.6), got 0.7"});
}

TEST(ConfigErrors, CurriculumStartLevelWithinLevels) {
  const Edited e = with_line("curriculum", "init_max_level", "init_max_level: 50");
  expect_parts(error_of(e.text), {at(e.line), "curriculum.init_max_level must be in [0, 49], got 50"});
}

TEST(ConfigErrors, EmptyValueIsLocatedAtItsKey) {
  const Edited e = with_line("paths", "R_wp", "R_wp:");
  expect_parts(error_of(e.text), {at(e.line), "paths.R_wp must be a number, got nothing"});
}

TEST(ConfigErrors, SyntaxErrorAndTopLevel) {
  const Edited e = with_line("paths", "R_wp", "R_wp: 0.5\n     oops: 3");
  expect_parts(error_of(e.text), {at(e.line + 1), "YAML syntax error"});
  expect_parts(error_of("- 1\n- 2\n"), {"bad.yaml:1:", "the top level must be a mapping"});
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

TEST(Config, FullBodyFileIsAnOverlayOfThePaperFile) {
  const Config paper = load_config(testing::repo_path("configs/paper.yaml"));
  const Config c = load_config(testing::repo_path("configs/full_body.yaml"));
  EXPECT_EQ(c.locomotion.model, LocomotionFidelity::kFullBody);
  EXPECT_DOUBLE_EQ(c.sim.dt, 0.005);
  EXPECT_EQ(c.sim.decimation(), 10);
  EXPECT_DOUBLE_EQ(c.rewards.w_3, paper.rewards.w_3);  // the rest is the base's
  EXPECT_EQ(c.ppo.actor_hidden_dims, paper.ppo.actor_hidden_dims);
}

std::string error_of_file(const std::string& path) {
  try {
    load_config(path);
  } catch (const UserError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no UserError for " << path;
  return "";
}

class ConfigOverlay : public testing::TempDirTest {
 protected:
  ConfigOverlay() : TempDirTest("tandem_overlay") {}
};

TEST_F(ConfigOverlay, ErrorsNameTheFileTheValueCameFrom) {
  const std::string base = write("base.yaml", paper_text());
  const std::string over = write("over.yaml", "base: base.yaml\nrewards:\n  w_3: -1.0\n  alpha: -2.0\n");
  expect_parts(error_of_file(over), {over + ":4:", "rewards.alpha", "must be in [0, 1000]", "-2.0"});
  { std::ofstream(over) << "base: base.yaml\nrewards:\n  w_33: 1.0\n"; }
  expect_parts(error_of_file(over), {over + ":3:", "rewards.w_33", "not in its base"});
  { std::ofstream(over) << "base: over.yaml\n"; }
  expect_parts(error_of_file(over), {"nested", "cycle"});
  { std::ofstream(over) << "base: base.yaml\nrewards:\n  w_3: -1.0\n"; }
  const Config c = load_config(over);
  EXPECT_DOUBLE_EQ(c.rewards.w_3, -1.0);
  EXPECT_DOUBLE_EQ(c.rewards.alpha, 10.0);
  // Errors in values the overlay did not touch name the base file.
  { std::ofstream(base) << with_line("paths", "R_wp", "R_wp: -1").text; }
  expect_parts(error_of_file(over), {base + ":", "paths.R_wp", "must be in [0.01, 10]"});
  // A key this build does not know, in the base and set again by the overlay: named at the overlay's line (the
  // file and the line of one place, not the overlay's name with the base's line).
  const Edited extra = with_line("rewards", "w_3", "w_3: -7.5\n  w_33: 0.0");
  { std::ofstream(base) << extra.text; }
  { std::ofstream(over) << "base: base.yaml\nrewards:\n  w_33: 1.0\n"; }
  expect_parts(error_of_file(over), {over + ":3:", "unknown key 'rewards.w_33'"});
  // Only in the base: named at the base's line.
  { std::ofstream(over) << "base: base.yaml\nrewards:\n  w_3: -1.0\n"; }
  expect_parts(error_of_file(over), {base + ":" + std::to_string(extra.line + 1) + ":", "unknown key 'rewards.w_33'"});
}

TEST(Config, SetOverridesAKeyAndRejectsUnknownOnes) {
  const std::string path = testing::repo_path("configs/paper.yaml");
  const Config c = load_config(path, {"rewards.w_3=-2.5", "ppo.actor_hidden_dims=[64, 64]"});
  EXPECT_DOUBLE_EQ(c.rewards.w_3, -2.5);
  EXPECT_EQ(c.ppo.actor_hidden_dims, (std::vector<int>{64, 64}));
  try {
    load_config(path, {"rewards.w_33=1"});
    FAIL() << "unknown key accepted";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key 'rewards.w_33'"), std::string::npos) << e.what();
  }
  try {
    load_config(path, {"rewards.alpha=-3"});
    FAIL() << "bad value accepted";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("--set rewards.alpha"), std::string::npos) << e.what();
  }
}

TEST(Config, QuadrupedAndGaitValuesAreValidated) {
  expect_parts(error_of(with_line("quadruped", "stand_height", "stand_height: 0.9").text),
               {"quadruped.stand_height", "knees bent", "0.9"});
  expect_parts(error_of(with_line("quadruped", "kfe_range", "kfe_range: [-2.6, 0.2]").text),
               {"quadruped.kfe_range", "negative"});
  expect_parts(error_of(with_line("quadruped", "shank_length", "shank_length: 0.05").text),
               {"quadruped.shank_radius", "shank above the foot", "shank_length 0.05"});
  expect_parts(error_of(with_line("locomotion_task", "physics_dt", "physics_dt: 0.003").text),
               {"locomotion_task.physics_dt", "gait.policy_dt"});
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

/// The dotted paths of every leaf of a YAML mapping (a list is a leaf).
void leaf_keys(const YAML::Node& node, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& kv : node) {
    const std::string key = prefix + kv.first.as<std::string>();
    if (kv.second.IsMap())
      leaf_keys(kv.second, key + ".", out);
    else
      out.push_back(key);
  }
}

TEST(ConfigKeys, TheCodeListsEveryKeyOfThePaperFileOnce) {
  std::vector<std::string> in_file;
  leaf_keys(YAML::LoadFile(kPaperPath), "", in_file);
  std::vector<std::string> in_code;
  for (const auto& [section, keys] : config_keys())
    for (const ConfigKeyDoc& k : keys) {
      in_code.push_back(section.empty() ? k.name : section + "." + k.name);
      EXPECT_FALSE(k.doc.empty()) << in_code.back() << " has no meaning in its list";
    }
  std::sort(in_file.begin(), in_file.end());
  std::sort(in_code.begin(), in_code.end());
  EXPECT_EQ(std::adjacent_find(in_code.begin(), in_code.end()), in_code.end()) << "a key listed twice";
  std::vector<std::string> only_file, only_code;
  std::set_difference(in_file.begin(), in_file.end(), in_code.begin(), in_code.end(), std::back_inserter(only_file));
  std::set_difference(in_code.begin(), in_code.end(), in_file.begin(), in_file.end(), std::back_inserter(only_code));
  EXPECT_TRUE(only_file.empty()) << "in configs/paper.yaml, not in the code's lists: " << only_file.front();
  EXPECT_TRUE(only_code.empty()) << "in the code's lists, not in configs/paper.yaml: " << only_code.front();
  EXPECT_GT(in_code.size(), 300u);
}

}  // namespace
}  // namespace tandem
