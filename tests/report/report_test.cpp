#include "report/report.h"

#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "core/error.h"
#include "support/files.h"

namespace tandem {
namespace {

namespace fs = std::filesystem;

const std::string kPaperFile = std::string(TANDEM_SOURCE_DIR) + "/configs/paper_results.yaml";
const std::string kBoxesFile = std::string(TANDEM_SOURCE_DIR) + "/configs/scenarios/boxes.yaml";

class ReportTest : public testing::TempDirTest {
 protected:
  ReportTest() : TempDirTest("tandem_report") {}
};

using testing::read_all;
using testing::user_error;

/// A rollout through the Boxes scenario's two waypoints: to (3, 0) along x, then at 45 deg to (6.89, 3.89).
RolloutResult boxes_rollout(bool success) {
  RolloutResult r;
  const double dt = 0.05, speed = 0.5;
  const double leg1 = 3.0, leg2 = 5.5;
  const int n = static_cast<int>((leg1 + leg2) / (speed * dt));
  for (int i = 0; i <= (success ? n : n / 3); ++i) {
    const double s = speed * dt * i;
    const double x = s < leg1 ? s : leg1 + (s - leg1) * std::cos(M_PI / 4);
    const double y = s < leg1 ? 0.0 : (s - leg1) * std::sin(M_PI / 4);
    const double yaw = s < leg1 ? 0.0 : M_PI / 4;
    RolloutSample smp;
    smp.t = dt * i;
    smp.object = {x, y, yaw};
    smp.base1 = {x + std::sin(yaw), y - std::cos(yaw), yaw};
    smp.base2 = {x - std::sin(yaw), y + std::cos(yaw), yaw};
    r.samples.push_back(smp);
  }
  r.success = r.collision_free = success;
  r.reason = success ? EndReason::kGoal : EndReason::kTimeOut;
  r.time_s = r.samples.back().t;
  r.length_agent1 = r.length_agent2 = r.length_object = speed * r.time_s;
  return r;
}

EvalResult result(const std::string& scenario, const std::string& method, double sr, MeanStd l1, MeanStd l2,
                  MeanStd lo) {
  EvalResult r;
  r.scenario = scenario;
  r.method = method;
  r.trials = 100;
  r.duration_s = 70.0;
  r.bar_length = 2.0;
  r.success_rate = sr;
  r.collision_free_success_rate = std::max(0.0, sr - 0.01);
  r.success_rate_ci95 = wilson_interval(static_cast<int>(std::lround(100 * sr)), 100);
  r.collision_free_success_rate_ci95 =
      wilson_interval(static_cast<int>(std::lround(100 * r.collision_free_success_rate)), 100);
  r.action_metrics = true;
  r.mean_action_rate = 0.0123;
  r.fraction_at_bounds = 0.045;
  r.control_rate_hz = 20.0;
  r.decisions_per_s = 5000.0;
  r.length_agent1 = l1, r.length_agent2 = l2, r.length_object = lo;
  r.time_to_goal = {21.5, 1.25, 99};
  return r;
}

/// PPO on the three paper scenarios with the paper's own values (boxes keeps a failed and a successful trial),
/// the scripted controller on Boxes, and two generalization runs.
ReportInput sample_input() {
  ReportInput in;
  in.main.push_back(result("empty", "ppo", 1.0, {8.0, 0.14, 100}, {8.48, 0.14, 100}, {8.15, 0.05, 100}));
  in.main.push_back(result("corridor", "ppo", 0.99, {8.77, 0.30, 99}, {8.80, 0.50, 99}, {7.95, 0.21, 99}));
  EvalResult boxes = result("boxes", "ppo", 0.99, {10.42, 1.87, 99}, {8.82, 1.69, 99}, {8.78, 1.54, 99});
  boxes.rollouts = {boxes_rollout(false), boxes_rollout(true)};
  in.main.push_back(boxes);
  EvalResult scripted = result("boxes", "scripted", 0.5, {11.0, 2.0, 5}, {12.0, 2.0, 5}, {10.0, 1.0, 5});
  scripted.rollouts = {boxes_rollout(false)};
  scripted.mean_action_rate = 0.25;
  scripted.fraction_at_bounds = 0.5;
  in.main.push_back(scripted);
  EvalResult g1 = result("corridor_2p5", "ppo", 0.9, {}, {}, {7.5, 0.4, 90});
  g1.bar_length = 2.5;
  EvalResult g2 = result("corridor_3p0", "ppo", 0.0, {}, {}, {});
  g2.bar_length = 3.0;
  g2.time_to_goal = {};
  in.generalization = {g1, g2};
  in.policy_path = "policies/ppo_paper.pt";
  in.command = "tandem report --policy policies/ppo_paper.pt --out runs/report";
  return in;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(PaperResults, TheShippedTableLoads) {
  const PaperResults p = load_paper_results(kPaperFile);
  ASSERT_EQ(p.cells.size(), 3u);
  for (const auto& [scenario, methods] : p.cells) EXPECT_EQ(methods.size(), 5u) << scenario;
  const PaperCell* boxes = p.find("boxes", "ours");
  ASSERT_NE(boxes, nullptr);
  EXPECT_DOUBLE_EQ(boxes->success_rate, 0.99);
  EXPECT_DOUBLE_EQ(boxes->lo_mean, 8.78);
  EXPECT_DOUBLE_EQ(boxes->lo_std, 1.54);
  EXPECT_DOUBLE_EQ(boxes->l1_mean, 10.42);
  EXPECT_DOUBLE_EQ(boxes->l2_std, 1.69);
  EXPECT_EQ(boxes->frequency, "20 Hz");
  EXPECT_DOUBLE_EQ(p.find("corridor", "mappo")->success_rate, 0.81);
  EXPECT_DOUBLE_EQ(p.find("boxes", "mappo")->success_rate, 0.16);
  EXPECT_EQ(p.find("empty", "planner_local_100")->frequency, "1e-2 Hz");
  EXPECT_EQ(p.find("corridor", "planner_local_1500")->frequency, "1e-3 Hz");
  EXPECT_EQ(p.find("boxes", "planner_full_1500")->frequency, "--");
  EXPECT_DOUBLE_EQ(p.find("empty", "planner_full_1500")->lo_mean, 8.65);
  EXPECT_EQ(p.find("boxes", "ppo"), nullptr);
  EXPECT_EQ(p.find("dynamic", "ours"), nullptr);
}

TEST(PaperResults, MethodMapping) {
  EXPECT_EQ(paper_method_for("ppo"), "ours");
  EXPECT_EQ(paper_method_for("mappo"), "mappo");
  EXPECT_EQ(paper_method_for("planner_local_100"), "planner_local_100");
  EXPECT_EQ(paper_method_for("planner_full_1500"), "planner_full_1500");
  EXPECT_EQ(paper_method_for("scripted"), "");
}

TEST_F(ReportTest, MalformedPaperFilesNameTheLine) {
  const std::string cell =
      "    frequency: \"20 Hz\"\n    L_agent1: {mean: 1, std: 0.1}\n"
      "    L_agent2: {mean: 1, std: 0.1}\n    L_obj: {mean: 1, std: 0.1}\n";
  const std::string bad_number = write("bad_number.yaml", "boxes:\n  ours:\n    success_rate: 99%\n" + cell);
  EXPECT_NE(user_error([&] { load_paper_results(bad_number); }).find("bad_number.yaml:3: boxes.ours.success_rate"),
            std::string::npos);

  const std::string fraction = write("fraction.yaml", "boxes:\n  ours:\n    success_rate: 99\n" + cell);
  EXPECT_NE(
      user_error([&] { load_paper_results(fraction); }).find("fraction.yaml:3: boxes.ours.success_rate must be in"),
      std::string::npos);

  const std::string unknown_method =
      write("method.yaml", "boxes:\n  ours:\n    success_rate: 0.99\n" + cell + "  maddpg:\n    success_rate: 0.5\n");
  EXPECT_NE(user_error([&] { load_paper_results(unknown_method); }).find("method.yaml:8: unknown key 'boxes.maddpg'"),
            std::string::npos);

  const std::string missing =
      write("missing.yaml", "corridor:\n  mappo:\n    success_rate: 0.81\n    frequency: 20 Hz\n");
  EXPECT_NE(
      user_error([&] { load_paper_results(missing); }).find("missing.yaml:3: corridor.mappo.L_agent1 is required"),
      std::string::npos);

  const std::string syntax = write("syntax.yaml", "boxes:\n  ours: {success_rate: 0.99\n");
  EXPECT_NE(user_error([&] { load_paper_results(syntax); }).find("syntax.yaml:"), std::string::npos);

  const std::string bad_std = write("std.yaml",
                                    "boxes:\n  ours:\n    success_rate: 0.99\n    frequency: 20 Hz\n"
                                    "    L_agent1: {mean: 1, std: 0.1}\n    L_agent2: {mean: 1, std: x}\n"
                                    "    L_obj: {mean: 1, std: 0.1}\n");
  EXPECT_NE(user_error([&] { load_paper_results(bad_std); }).find("std.yaml:6: boxes.ours.L_agent2.std"),
            std::string::npos);

  EXPECT_NE(user_error([&] { load_paper_results(file("absent.yaml")); }).find("absent.yaml"), std::string::npos);
  const std::string none = write("none.yaml", "dynamic:\n  ours: {}\n");
  EXPECT_NE(user_error([&] { load_paper_results(none); }).find("none.yaml:1: unknown key 'dynamic'"),
            std::string::npos);
}

TEST_F(ReportTest, WritesMarkdownCsvJsonAndFigures) {
  const PaperResults paper = load_paper_results(kPaperFile);
  const Scenario boxes = load_scenario(kBoxesFile);
  const ReportInput in = sample_input();
  const std::string out = file("report");
  write_report(in, paper, boxes, out);
  for (const char* name :
       {"report.md", "report.csv", "report.json", "boxes_trajectories.png", "boxes_trajectories.svg"})
    EXPECT_GT(fs::file_size(fs::path(out) / name), 0u) << name;

  const std::string md = read_all(out + "/report.md");
  EXPECT_NE(md.find("| scenario | metric | ppo (paper: Ours) | scripted |"), std::string::npos) << md;
  // Rates with their 95 % Wilson intervals (99/100: [94.6, 99.8], 50/100: [40.4, 59.6], 100/100: [96.3, 100]);
  // collision-free success beside SR (98/100: [93.0, 99.4], 49/100: [39.4, 58.7]), with no paper value.
  EXPECT_NE(md.find("| **Boxes** | SR | 99% [94.6, 99.8] (paper 99%) | 50% [40.4, 59.6] |\n"
                    "|  | CF-SR | 98% [93.0, 99.4] | 49% [39.4, 58.7] |\n"
                    "|  | f | 20 Hz (paper 20 Hz) | 20 Hz |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| **Empty** | SR | 100% [96.3, 100.0] (paper 100%) | -- |"), std::string::npos) << md;
  EXPECT_NE(md.find("| CF-SR | 99% [94.6, 99.8] | -- |"), std::string::npos) << md;
  // The smoothness rows follow the paper's rows.
  EXPECT_NE(md.find("| L_obj [m] | 8.78 ± 1.54 (paper 8.78 ± 1.54) | 10.00 ± 1.00 |\n"
                    "|  | Δa | 0.012 | 0.250 |\n"
                    "|  | at bounds | 4.5% | 50.0% |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| Δa | 0.012 | -- |"), std::string::npos) << md;
  EXPECT_NE(md.find("95 % Wilson score interval"), std::string::npos);
  EXPECT_NE(md.find("| f | 20 Hz (paper 20 Hz) |"), std::string::npos);
  EXPECT_NE(md.find("| L_obj [m] | 8.78 ± 1.54 (paper 8.78 ± 1.54) | 10.00 ± 1.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| L_agent1 [m] | 8.77 ± 0.30 (paper 8.77 ± 0.30) | -- |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Generalization"), std::string::npos);
  EXPECT_NE(
      md.find("| scenario | method | bar length [m] | SR | CF-SR | L_obj [m] | time to goal [s] | Δa | at bounds |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| corridor_2p5 | ppo | 2.50 | 90% [82.6, 94.5] | 89% [81.4, 93.7] | 7.50 ± 0.40 | 21.5 ± 1.2 | "
                    "0.012 | 4.5% |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| corridor_3p0 | ppo | 3.00 | 0% [0.0, 3.7] | 0% [0.0, 3.7] |"), std::string::npos) << md;
  EXPECT_NE(md.find("![Boxes trajectories](boxes_trajectories.png)"), std::string::npos);
  EXPECT_NE(md.find("ppo: trial 2 of 2, goal in"), std::string::npos) << md;
  EXPECT_NE(md.find("- ppo: trials empty 100 x 70 s, corridor 100 x 70 s, boxes 100 x 70 s; 5000 decisions/s"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find(in.command), std::string::npos);
  EXPECT_NE(md.find(in.policy_path), std::string::npos);
  EXPECT_LT(md.find("## Generalization"), md.find(in.command));

  const std::vector<std::string> csv = lines_of(read_all(out + "/report.csv"));
  ASSERT_EQ(csv.size(), 1u + in.main.size() + in.generalization.size());
  EXPECT_EQ(csv[0],
            "table,scenario,method,paper_method,trials,duration_s,bar_length,success_rate,success_rate_ci95_lo,"
            "success_rate_ci95_hi,collision_free_success_rate,collision_free_success_rate_ci95_lo,"
            "collision_free_success_rate_ci95_hi,frequency_hz,decisions_per_s,mean_action_rate,fraction_at_bounds,"
            "l1_mean,l1_std,l2_mean,l2_std,lo_mean,lo_std,time_to_goal_mean,time_to_goal_std,paper_success_rate,"
            "paper_frequency,paper_l1_mean,paper_l1_std,paper_l2_mean,paper_l2_std,paper_lo_mean,paper_lo_std");
  const std::size_t columns = std::count(csv[0].begin(), csv[0].end(), ',');
  for (const std::string& line : csv) EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << line;
  EXPECT_EQ(csv[3],
            "main,boxes,ppo,ours,100,70,2,0.99,0.945514,0.998233,0.98,0.929988,0.994498,20,5000,0.0123,0.045,"
            "10.42,1.87,8.82,1.69,8.78,1.54,21.5,1.25,0.99,20 Hz,10.42,1.87,8.82,1.69,8.78,1.54");
  EXPECT_EQ(csv[4].substr(0, 22), "main,boxes,scripted,,1");
  EXPECT_EQ(csv[4].substr(csv[4].size() - 8), ",,,,,,,,");
  EXPECT_EQ(csv[6].substr(0, 34), "generalization,corridor_3p0,ppo,,1");

  const nlohmann::json j = nlohmann::json::parse(read_all(out + "/report.json"));
  EXPECT_EQ(j["main"].size(), in.main.size());
  EXPECT_EQ(j["generalization"].size(), in.generalization.size());
  EXPECT_EQ(j["main"][2]["paper"]["path_length"]["object"]["std"], 1.54);
  EXPECT_TRUE(j["main"][3]["paper"].is_null());
  EXPECT_DOUBLE_EQ(j["main"][2]["collision_free_success_rate"].get<double>(), 0.98);
  EXPECT_NEAR(j["main"][2]["success_rate_ci95"][0].get<double>(), 0.945514, 1e-6);
  EXPECT_NEAR(j["main"][2]["collision_free_success_rate_ci95"][1].get<double>(), 0.994498, 1e-6);
  EXPECT_DOUBLE_EQ(j["main"][3]["mean_action_rate"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(j["main"][3]["fraction_at_bounds"].get<double>(), 0.5);
  EXPECT_FALSE(j["main"][2].contains("collision_free_rate"));
  EXPECT_NEAR(j["generalization"][0]["collision_free_success_rate_ci95"][0].get<double>(), 0.813687, 1e-6);
  EXPECT_EQ(j["policy"], in.policy_path);

  // The figure has two panels (ppo and scripted), so it is wider than a single rollout figure.
  cairo_surface_t* img = cairo_image_surface_create_from_png((out + "/boxes_trajectories.png").c_str());
  ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
  const Trajectory single = to_trajectory(in.main[2].rollouts[1], 2.0, 0.9, 0.5);
  EXPECT_GT(cairo_image_surface_get_width(img), rollout_figure_layout(boxes, single).width);
  cairo_surface_destroy(img);
  EXPECT_NE(read_all(out + "/boxes_trajectories.svg").find("<svg"), std::string::npos);
}

TEST_F(ReportTest, PlannerColumnsAndSlowRates) {
  ReportInput in;
  EvalResult planner = result("corridor", "planner_local_100", 0.3, {9.0, 2.0, 3}, {9.3, 1.2, 3}, {7.4, 0.6, 3});
  planner.control_rate_hz = 0.01;
  EvalResult slow = result("corridor", "planner_full_1500", 1.0, {9.0, 0.9, 10}, {9.4, 0.9, 10}, {7.6, 0.3, 10});
  slow.control_rate_hz = 0.0025;
  planner.action_metrics = slow.action_metrics = false;  // kinematic planners issue no commands
  in.main = {planner, slow};
  write_report(in, load_paper_results(kPaperFile), load_scenario(kBoxesFile), file("planners"));
  const std::string md = read_all(file("planners/report.md"));
  EXPECT_NE(md.find("planner_local_100 (paper: Opt.-based local, n_samples 100)"), std::string::npos) << md;
  EXPECT_NE(md.find("| **Corridor** | SR | 30% [21.9, 39.6] (paper 30%) | 100% [96.3, 100.0] (paper 100%) |\n"
                    "|  | CF-SR | 29% [21.0, 38.5] | 99% [94.6, 99.8] |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("|  | Δa | -- | -- |\n|  | at bounds | -- | -- |"), std::string::npos) << md;
  const std::vector<std::string> csv = lines_of(read_all(file("planners/report.csv")));
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_NE(csv[1].find(",0.01,5000,,,9,"), std::string::npos) << "no smoothness figures: " << csv[1];
  const nlohmann::json j = nlohmann::json::parse(read_all(file("planners/report.json")));
  EXPECT_TRUE(j["main"][0]["mean_action_rate"].is_null());
  EXPECT_NE(md.find("| f | 1e-2 Hz (paper 1e-2 Hz) | 2.5e-3 Hz (paper --) |"), std::string::npos) << md;
}

TEST_F(ReportTest, PlannerResultsShowTheirReplanningRateAndTheFigureKeepsTheChosenMethods) {
  ReportInput in = sample_input();  // ppo and scripted on the three scenarios
  EvalResult planner = result("boxes", "planner_local_1500", 1.0, {9.3, 1.5, 10}, {9.2, 0.8, 10}, {8.4, 0.4, 10});
  planner.control_rate_hz = 0.0;  // kinematic execution has no control loop
  planner.trials = 10;
  planner.duration_s = 0.0;  // no time limit
  planner.plans = 90;
  planner.frequency_hz = 14.7;
  planner.success_rate_ci95 = wilson_interval(10, 10);
  planner.collision_free_success_rate = 0.9;
  planner.collision_free_success_rate_ci95 = wilson_interval(9, 10);
  planner.mean_action_rate = 0.3;  // low-level execution measures its commands; the Markdown shows RL methods' only
  planner.rollouts = in.main[2].rollouts;
  in.main.push_back(planner);
  in.figure_methods = {"planner_local_1500", "ppo"};
  write_report(in, load_paper_results(kPaperFile), load_scenario(kBoxesFile), file("replan"));
  const std::string md = read_all(file("replan/report.md"));
  EXPECT_NE(md.find("14.7 Hz (paper 1e-3 Hz)"), std::string::npos) << md;
  // 10/10: [10/(10+z^2), 1] = [72.2, 100]; 9/10: [59.6, 98.2].
  EXPECT_NE(md.find("| 50% [40.4, 59.6] | 100% [72.2, 100.0] (paper 80%) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 49% [39.4, 58.7] | 90% [59.6, 98.2] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Δa | 0.012 | 0.250 | -- |"), std::string::npos) << md;
  EXPECT_NE(read_all(file("replan/report.csv")).find(",14.7,5000,0.3,0.045,"), std::string::npos);
  EXPECT_NE(md.find("- planner_local_1500: trials boxes 10 x no time limit; 90 plans at 14.7 plans/s"),
            std::string::npos)
      << md;
  // Two panels (figure_methods) against three (all Boxes methods: ppo, scripted, planner).
  in.figure_methods.clear();
  write_report(in, load_paper_results(kPaperFile), load_scenario(kBoxesFile), file("replan_all"));
  const auto png_width = [](const std::string& path) {
    cairo_surface_t* img = cairo_image_surface_create_from_png(path.c_str());
    const int w = cairo_image_surface_get_width(img);
    cairo_surface_destroy(img);
    return w;
  };
  EXPECT_LT(png_width(file("replan/boxes_trajectories.png")), png_width(file("replan_all/boxes_trajectories.png")));
}

TEST_F(ReportTest, WithoutBoxesThereIsNoFigure) {
  ReportInput in = sample_input();
  in.main.resize(2);
  write_report(in, load_paper_results(kPaperFile), load_scenario(kBoxesFile), file("out"));
  EXPECT_FALSE(fs::exists(file("out/boxes_trajectories.png")));
  EXPECT_NE(read_all(file("out/report.md")).find("no trajectory figure"), std::string::npos);
}

TEST_F(ReportTest, DuplicateResultsAreUserErrors) {
  ReportInput in = sample_input();
  in.main.push_back(in.main.front());
  EXPECT_NE(user_error([&] {
              write_report(in, PaperResults{}, load_scenario(kBoxesFile), file("dup"));
            }).find("two main results for scenario 'empty' and method 'ppo'"),
            std::string::npos);
}

TEST(ReportTrajectory, ConvertsSamples) {
  const RolloutResult r = boxes_rollout(true);
  const Trajectory t = to_trajectory(r, 2.5, 0.8, 0.4);
  ASSERT_EQ(t.samples.size(), r.samples.size());
  EXPECT_DOUBLE_EQ(t.bar_length, 2.5);
  EXPECT_DOUBLE_EQ(t.base_length, 0.8);
  EXPECT_DOUBLE_EQ(t.base_width, 0.4);
  EXPECT_DOUBLE_EQ(t.samples.back().object.x, r.samples.back().object.x);
  EXPECT_DOUBLE_EQ(t.samples[10].base2.y, r.samples[10].base2.y);
  EXPECT_DOUBLE_EQ(t.samples[10].t, r.samples[10].t);
}

}  // namespace
}  // namespace tandem
