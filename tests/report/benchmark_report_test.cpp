#include "report/benchmark_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/io.h"

namespace tandem {
namespace {

EvalResult result(const std::string& scenario, const std::string& method, int trials, int successes, int clean,
                  double spl) {
  EvalResult r;
  r.scenario = scenario;
  r.method = method;
  r.trials = trials;
  r.success_rate = static_cast<double>(successes) / trials;
  r.collision_free_success_rate = static_cast<double>(clean) / trials;
  r.spl = r.spl_collision_free = spl;
  r.agent_path_ratio = 1.2;
  r.length_object.n = successes;
  return r;
}

TEST(SummarizeBenchmark, PoolsTheTrialsOfAClassAndOverall) {
  const std::vector<BenchmarkCell> cells = {
      {"moving", result("a", "ppo", 50, 50, 40, 0.9)},
      {"moving", result("b", "ppo", 50, 40, 30, std::nan(""))},  // no shortest route: left out of SPL
      {"dead_end", result("c", "ppo", 20, 0, 0, 0.0)},
      {"moving", result("a", "mappo", 50, 25, 25, 0.5)},
  };
  const auto s = summarize_benchmark(cells);
  // Classes in order of appearance, then overall; each with the methods that have results there.
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s[0].category, "moving");
  EXPECT_EQ(s[0].method, "ppo");
  EXPECT_EQ(s[0].trials, 100);
  EXPECT_EQ(s[0].successes, 90);
  EXPECT_EQ(s[0].collision_free, 70);
  EXPECT_DOUBLE_EQ(s[0].collision_free_success_rate, 0.7);
  EXPECT_DOUBLE_EQ(s[0].worst_collision_free, 0.6);
  EXPECT_DOUBLE_EQ(s[0].spl, 0.9);  // b has none
  const WilsonInterval w = wilson_interval(70, 100);
  EXPECT_DOUBLE_EQ(s[0].collision_free_success_rate_ci95.lo, w.lo);
  EXPECT_EQ(s[1].method, "mappo");
  EXPECT_EQ(s[2].category, "dead_end");
  EXPECT_EQ(s[3].category, "overall");
  EXPECT_EQ(s[3].trials, 120);
  EXPECT_EQ(s[3].collision_free, 70);
  EXPECT_NEAR(s[3].spl, (50 * 0.9 + 20 * 0.0) / 70.0, 1e-12);  // trial-weighted
  EXPECT_EQ(s[4].method, "mappo");
}

TEST(WriteBenchmarkReport, WritesTheTablesAndNamesEveryClass) {
  const std::string dir = ::testing::TempDir() + "tandem_benchmark_report";
  std::filesystem::remove_all(dir);
  const std::vector<BenchmarkCell> cells = {{"moving", result("a", "ppo", 10, 9, 8, 0.8)},
                                            {"", result("b", "ppo", 10, 10, 10, 1.0)}};
  write_benchmark_report(cells, {}, "none", 0.9, 0.5, "tandem report --benchmark X", dir);
  const std::string md = read_file(dir + "/benchmark.md");
  EXPECT_NE(md.find("| moving |"), std::string::npos);
  EXPECT_NE(md.find("| unclassified |"), std::string::npos);
  EXPECT_NE(md.find("**overall**"), std::string::npos);
  EXPECT_NE(md.find("80.0 ["), std::string::npos);
  EXPECT_NE(read_file(dir + "/benchmark.csv").find("a,moving,ppo,10,0.9,0.8"), std::string::npos);
  EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/benchmark.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tandem
