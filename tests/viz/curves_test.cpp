#include "viz/curves.h"

#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/error.h"
#include "support/files.h"

namespace tandem {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTerms{
    "tracking_command",     "align_object_to_command", "distance_from_obstacles", "internal_forces",
    "undesired_contacts",   "stand_in_place",          "object_acceleration",     "action_rate",
    "base_angular_velocity"};

/// log.csv's header as train_log_columns writes it for the env's nine reward terms.
std::string real_header() {
  std::vector<std::string> c = {"iteration",    "mean_return", "mean_episode_length_s",
                                "success_rate", "mean_level",  "episodes"};
  for (const std::string& t : kTerms) c.push_back("term_" + t);
  for (const char* k :
       {"value_loss", "surrogate_loss", "entropy", "kl", "learning_rate", "mean_std", "env_steps_per_s", "collect_s",
        "update_s", "elapsed_s", "eta_s", "peak_rss_mib", "invalid_action_resets", "diverged_resets"})
    c.push_back(k);
  std::string h;
  for (const std::string& s : c) h += (h.empty() ? "" : ",") + s;
  return h;
}

/// One synthetic row of iteration `it` (of `n`): improving return, success and level, decaying losses.
std::string synthetic_row(int it, int n) {
  const double f = static_cast<double>(it) / n;
  std::string s = std::to_string(it) + "," + std::to_string(-20.0 + 40.0 * f + std::sin(it)) + ",30," +
                  std::to_string(std::min(1.0, f * 1.2)) + "," + std::to_string(45.0 * f) + ",64";
  for (std::size_t k = 0; k < kTerms.size(); ++k)
    s += "," + std::to_string((k == 0 ? 10.0 * f : -(1.0 + k) * (1.0 - 0.5 * f)) + 0.2 * std::cos(it + k));
  s += "," + std::to_string(5.0 * std::exp(-3.0 * f)) + ",-0.01,8.5," + std::to_string(0.01 + 0.005 * std::sin(it)) +
       "," + std::to_string(3e-4 * (1.0 + 0.5 * std::sin(0.1 * it))) + "," + std::to_string(1.0 - 0.6 * f) + "," +
       std::to_string(25000.0 + 500.0 * std::sin(it)) + ",2.1,0.8," + std::to_string(3.0 * it) + "," +
       std::to_string(3.0 * (n - it)) + ",900.0,0,0";
  return s;
}

class CurvesTest : public testing::TempDirTest {
 protected:
  CurvesTest() : TempDirTest("tandem_curves") {}
  std::string synthetic_log(int n) const {
    std::string text = real_header() + "\n";
    for (int it = 1; it <= n; ++it) text += synthetic_row(it, n) + "\n";
    return write("log.csv", text);
  }
};

using testing::read_all;
using testing::user_error;

TEST_F(CurvesTest, ReadsTheRealHeader) {
  const TrainingLog log = read_training_log(synthetic_log(40));
  EXPECT_EQ(log.columns.size(), 6u + kTerms.size() + 14u);
  ASSERT_EQ(log.rows.size(), 40u);
  EXPECT_EQ(log.values("iteration").front(), 1.0);
  EXPECT_EQ(log.values("iteration").back(), 40.0);
  EXPECT_NEAR(log.values("elapsed_s").back(), 120.0, 1e-9);
  EXPECT_GE(log.column("term_base_angular_velocity"), 0);
  EXPECT_EQ(log.column("no_such_column"), -1);
}

TEST_F(CurvesTest, ReadsTheDistillationColumnsWhenPresent) {
  std::string text = real_header() + ",distill_loss,moving_teacher_share\n";
  for (int it = 1; it <= 5; ++it) text += synthetic_row(it, 5) + ",0.11,0.35\n";
  const TrainingLog log = read_training_log(write("distilled.csv", text));
  ASSERT_EQ(log.rows.size(), 5u);
  EXPECT_EQ(log.values("distill_loss").back(), 0.11);
  EXPECT_EQ(log.values("moving_teacher_share").front(), 0.35);
  EXPECT_EQ(read_training_log(synthetic_log(3)).column("distill_loss"), -1) << "older logs have none";
}

TEST_F(CurvesTest, DrawsPngAndSvg) {
  const std::string csv = synthetic_log(300);
  const std::string png = file("curves.png"), svg = file("curves.svg");
  draw_learning_curves(csv, png);
  draw_learning_curves(csv, svg);
  ASSERT_TRUE(fs::exists(png));
  EXPECT_EQ(read_all(png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  cairo_surface_t* img = cairo_image_surface_create_from_png(png.c_str());
  ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
  const int w = cairo_image_surface_get_width(img), h = cairo_image_surface_get_height(img);
  EXPECT_GT(w, 1500);
  EXPECT_GT(h, 450);
  // Something other than white and grey was drawn: a coloured curve.
  cairo_surface_flush(img);
  const unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  int coloured = 0;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const auto* p = reinterpret_cast<const std::uint32_t*>(data + v * stride) + u;
      const int r = (*p >> 16) & 0xff, g = (*p >> 8) & 0xff, b = *p & 0xff;
      if (std::max({r, g, b}) - std::min({r, g, b}) > 80) ++coloured;
    }
  EXPECT_GT(coloured, 1000);
  cairo_surface_destroy(img);
  const std::string text = read_all(svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_GT(text.size(), 10000u);
}

TEST_F(CurvesTest, OneRowAndAPartialLastRowDraw) {
  const std::string csv = write("one.csv", real_header() + "\n" + synthetic_row(1, 1) + "\n" + "2,1.5,30");
  const TrainingLog log = read_training_log(csv);
  EXPECT_EQ(log.rows.size(), 1u);
  draw_learning_curves(csv, file("one.png"));
  EXPECT_GT(fs::file_size(file("one.png")), 0u);
}

TEST_F(CurvesTest, BadLogsAreUserErrorsNamingFileAndColumn) {
  const std::string missing = file("absent.csv");
  EXPECT_NE(user_error([&] { draw_learning_curves(missing, file("x.png")); }).find(missing), std::string::npos);

  const std::string empty = write("empty.csv", "");
  EXPECT_NE(user_error([&] { read_training_log(empty); }).find("empty.csv: empty"), std::string::npos);

  const std::string header_only = write("header.csv", real_header() + "\n");
  EXPECT_NE(user_error([&] { read_training_log(header_only); }).find("header.csv: no logged iterations"),
            std::string::npos);

  const std::string unknown = write("unknown.csv", real_header() + ",reward_scale\n" + synthetic_row(1, 1) + ",1\n");
  EXPECT_NE(user_error([&] { read_training_log(unknown); }).find("unknown.csv:1: unknown column 'reward_scale'"),
            std::string::npos);

  std::string header = real_header();
  header.replace(header.find(",kl,"), 4, ",");
  const std::string no_kl = write("no_kl.csv", header + "\n");
  EXPECT_NE(user_error([&] { read_training_log(no_kl); }).find("no_kl.csv:1: missing column 'kl'"), std::string::npos);

  std::string row = synthetic_row(2, 3);
  row.replace(row.find(",30,"), 4, ",abc,");
  const std::string bad_number = write("bad.csv", real_header() + "\n" + synthetic_row(1, 3) + "\n" + row + "\n");
  EXPECT_NE(user_error([&] {
              draw_learning_curves(bad_number, file("bad.png"));
            }).find("bad.csv:3: column 'mean_episode_length_s' must be a number, got 'abc'"),
            std::string::npos);

  const std::string short_row = write("short.csv", real_header() + "\n1,2,3\n" + synthetic_row(2, 3) + "\n");
  EXPECT_NE(user_error([&] { read_training_log(short_row); }).find("short.csv:2: 3 fields, expected 29"),
            std::string::npos);

  EXPECT_NE(user_error([&] { draw_learning_curves(synthetic_log(3), file("curves.pdf")); }).find("curves.pdf"),
            std::string::npos);
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

TEST(LearningCurves, IterationsWithoutFinishedEpisodesAreNotPlottedAsZeros) {
  TrainingLog log;
  log.columns = {"iteration", "mean_return", "success_rate", "mean_level", "episodes", "term_tracking_command"};
  log.rows = {{1, 0, 0, 1.5, 0, 0}, {2, -3.0, 0.5, 1.6, 4, 2.0}};
  const TrainingLog m = mask_unmeasured_episode_stats(log);
  EXPECT_TRUE(std::isnan(m.rows[0][1]) && std::isnan(m.rows[0][2]) && std::isnan(m.rows[0][5]));
  EXPECT_EQ(m.rows[0][3], 1.5);  // the level is measured every iteration
  EXPECT_EQ(m.rows[1], log.rows[1]);
}

}  // namespace
}  // namespace tandem
