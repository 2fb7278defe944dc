// `tandem report --runs` (report/runs_report.h): the spread over runs against hand-computed means and
// population standard deviations, the files written, and runs that do not line up.
#include "report/runs_report.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>

#include "core/error.h"
#include "support/files.h"

namespace tandem {
namespace {

namespace fs = std::filesystem;

class RunsReportTest : public testing::TempDirTest {
 protected:
  RunsReportTest() : TempDirTest("tandem_runs_report") {}
};

using testing::read_all;

EvalResult result(const std::string& scenario, double sr, double cf, double length, int length_n, double time) {
  EvalResult r;
  r.scenario = scenario;
  r.method = "ppo";
  r.trials = 4;
  r.success_rate = sr;
  r.collision_free_success_rate = cf;
  r.length_object = {length, 0.1, length_n};
  r.time_to_goal = {time, 1.0, length_n};
  r.action_metrics = true;
  r.mean_action_rate = 0.1;
  return r;
}

/// Three runs on Corridor (SR 1, 0.75, 0.5; CF 1, 0.5, 0.0) and Boxes (the third run never succeeds).
std::vector<RunEvaluation> three_runs() {
  return {{"runs/a",
           "runs/a/latest.pt",
           "ppo",
           {result("corridor", 1.0, 1.0, 6.0, 4, 12.0), result("boxes", 1.0, 0.75, 8.0, 4, 13.0)}},
          {"runs/b",
           "runs/b/latest.pt",
           "ppo",
           {result("corridor", 0.75, 0.5, 7.0, 3, 14.0), result("boxes", 0.5, 0.5, 9.0, 2, 15.0)}},
          {"runs/c",
           "runs/c/latest.pt",
           "ppo",
           {result("corridor", 0.5, 0.0, 8.0, 2, 16.0), result("boxes", 0.0, 0.0, 0.0, 0, 0.0)}}};
}

TEST(RunsReport, MeansAndPopulationStdsOverTheRuns) {
  const std::vector<RunsSummaryRow> rows = summarize_runs(three_runs());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].scenario, "corridor");
  EXPECT_EQ(rows[0].trials, 4);
  EXPECT_EQ(rows[0].success_rate, (std::vector<double>{1.0, 0.75, 0.5}));
  // SR 1, 0.75, 0.5: mean 0.75, population std sqrt((0.0625 + 0 + 0.0625) / 3) = 0.2041.
  EXPECT_DOUBLE_EQ(rows[0].sr.mean, 0.75);
  EXPECT_NEAR(rows[0].sr.std, 0.20412414523, 1e-10);
  // CF 1, 0.5, 0: mean 0.5, std sqrt(0.5 / 3) = 0.4082.
  EXPECT_DOUBLE_EQ(rows[0].cf_sr.mean, 0.5);
  EXPECT_NEAR(rows[0].cf_sr.std, 0.40824829046, 1e-10);
  EXPECT_DOUBLE_EQ(rows[0].length_object.mean, 7.0);
  EXPECT_EQ(rows[0].length_object.n, 3);
  EXPECT_DOUBLE_EQ(rows[0].time_to_goal.mean, 14.0);
  // Boxes: the run without a success counts in SR but not in path length (8 and 9: mean 8.5, std 0.5).
  EXPECT_DOUBLE_EQ(rows[1].sr.mean, 0.5);
  EXPECT_EQ(rows[1].length_object.n, 2);
  EXPECT_DOUBLE_EQ(rows[1].length_object.mean, 8.5);
  EXPECT_DOUBLE_EQ(rows[1].length_object.std, 0.5);
  EXPECT_DOUBLE_EQ(rows[1].action_rate.mean, 0.1);
}

TEST(RunsReport, TheTableShowsEveryRunAndTheSpread) {
  const std::vector<RunEvaluation> runs = three_runs();
  const std::string md = runs_markdown_table(runs, summarize_runs(runs));
  EXPECT_NE(md.find("| corridor | 4 | 100 / 100 | 75 / 50 | 50 / 0 | 75.0 ± 20.4 | 50.0 ± 40.8 | 7.00 ± 0.82 | "
                    "14.0 ± 1.6 | 0.100 ± 0.000 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| boxes | 4 | 100 / 75 | 50 / 50 | 0 / 0 |"), std::string::npos) << md;
}

TEST_F(RunsReportTest, WritesMarkdownCsvAndJson) {
  write_runs_report(three_runs(), "tandem report --runs runs/a runs/b runs/c", file("out"));
  const std::string md = read_all(file("out/runs.md"));
  EXPECT_NE(md.find("`runs/b/latest.pt`"), std::string::npos);
  EXPECT_NE(md.find("tandem report --runs runs/a runs/b runs/c"), std::string::npos);
  const std::string csv = read_all(file("out/runs.csv"));
  EXPECT_NE(csv.find("runs/c,runs/c/latest.pt,boxes,4,0,0,,,0.1\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("mean,,corridor,4,0.75,0.5,7,14,0.1\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("std,,boxes,4,0.408248,0.311805,0.5,1,"), std::string::npos) << csv;
  const nlohmann::json j = nlohmann::json::parse(read_all(file("out/runs.json")));
  EXPECT_EQ(j["runs"].size(), 3u);
  EXPECT_EQ(j["summary"][0]["scenario"], "corridor");
  EXPECT_DOUBLE_EQ(j["summary"][0]["success_rate_over_runs"]["mean"].get<double>(), 0.75);
}

TEST(RunsReport, RunsThatDoNotLineUpAreUserErrors) {
  std::vector<RunEvaluation> runs = three_runs();
  runs[1].results.pop_back();
  EXPECT_THROW(summarize_runs(runs), UserError);
  runs = three_runs();
  runs[2].results[1].scenario = "empty";
  EXPECT_THROW(summarize_runs(runs), UserError);
  runs = three_runs();
  runs[1].results[0].trials = 5;
  EXPECT_THROW(summarize_runs(runs), UserError);
  runs = three_runs();
  runs[0].results.push_back(runs[0].results[0]);
  EXPECT_THROW(summarize_runs(runs), UserError);
  EXPECT_THROW(summarize_runs({}), UserError);
}

}  // namespace
}  // namespace tandem
