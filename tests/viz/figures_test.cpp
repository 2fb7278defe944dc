#include "viz/figures.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/error.h"
#include "support/files.h"

namespace tandem {
namespace {

namespace fs = std::filesystem;

class FiguresTest : public testing::TempDirTest {
 protected:
  FiguresTest() : TempDirTest("tandem_viz") {}
};

using testing::read_all;

/// Three levels of 10 m, one row, 2 m border: bounds 34 m x 14 m, a box in level 1 and two in level 2.
CurriculumTerrain tiny_terrain() {
  CurriculumTerrain ct;
  ct.levels = 3;
  ct.rows = 1;
  ct.sub_size = 10.0;
  ct.border = 2.0;
  std::vector<Box> boxes{
      {17.0, 7.0, 1.5, 1.5, 1.0, 0.0}, {26.0, 5.0, 1.2, 1.4, 1.0, 0.3}, {28.0, 10.0, 1.0, 1.0, 1.0, 0.0}};
  ct.terrain = make_terrain(std::move(boxes), Rect{0.0, 0.0, 34.0, 14.0}, 0.1);
  ct.target_occupancy = {0.0, 0.05, 0.1};
  ct.measured_occupancy = {0.0, 0.045, 0.09};
  return ct;
}

PathLibrary tiny_paths() {
  PathLibrary lib;
  lib.paths.push_back({{{3.0, 3.0}, {6.0, 8.0}, {10.0, 9.0}}, 10.4, 0});
  lib.paths.push_back({{{14.0, 3.0}, {20.0, 4.0}}, 6.1, 1});
  lib.paths.push_back({{{23.0, 12.0}, {31.0, 6.0}}, 10.0, 2});
  lib.by_level = {{0}, {1}, {2}};
  return lib;
}

/// Two static boxes beside a straight 10 m run along x, a box moving across ahead of it, two waypoints.
Scenario tiny_scenario() {
  Scenario s;
  s.name = "tiny";
  s.duration_s = 20.0;
  s.start = {0.0, 0.0, 0.0};
  s.waypoints = {{5.0, 0.0}, {10.0, 0.0}};
  s.obstacles = {{5.0, 4.0, 1.5, 1.5, 1.0, 0.0}, {5.0, -4.0, 1.5, 1.0, 1.0, 0.5}};
  MovingBox m;
  m.size_x = m.size_y = 1.0;
  m.keyframes = {{0.0, 12.0, 4.0, 0.0}, {10.0, 12.0, -4.0, 0.0}};
  s.moving_obstacles = {m};
  return s;
}

/// The object moves along +x at 1 m/s for 10 s; agent 1 is 1 m to its right (-y), agent 2 1 m to its left.
Trajectory straight_trajectory() {
  Trajectory tr;
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.1 * i;
    tr.samples.push_back({t, {t, 0.0, 0.0}, {t, -1.0, 0.0}, {t, 1.0, 0.0}});
  }
  return tr;
}

struct Pixel {
  int r = 0, g = 0, b = 0;
};

/// The colour of the pixel holding image point (u, v) of an ARGB32 surface with an opaque background.
Pixel pixel_at(cairo_surface_t* s, const Vec2& uv) {
  const int u = static_cast<int>(std::floor(uv.x())), v = static_cast<int>(std::floor(uv.y()));
  const unsigned char* data = cairo_image_surface_get_data(s);
  const auto word = *reinterpret_cast<const std::uint32_t*>(data + v * cairo_image_surface_get_stride(s) + 4 * u);
  return {static_cast<int>((word >> 16) & 0xff), static_cast<int>((word >> 8) & 0xff), static_cast<int>(word & 0xff)};
}

TEST_F(FiguresTest, TerrainPngHasSignatureAndLayoutSize) {
  const CurriculumTerrain ct = tiny_terrain();
  const std::string png = file("terrain.png");
  draw_terrain_figure(png, ct, tiny_paths(), 10);
  ASSERT_TRUE(fs::exists(png));
  const std::string bytes = read_all(png);
  ASSERT_GE(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));

  const FigureLayout layout = terrain_figure_layout(ct);
  EXPECT_GT(layout.width, 2400);           // plot area alone is ~2400 px wide
  EXPECT_LT(layout.height, layout.width);  // the terrain is wider than tall, aspect kept
  EXPECT_NEAR(layout.scale, 2400.0 / 34.0, 1e-9);
  cairo_surface_t* img = cairo_image_surface_create_from_png(png.c_str());
  ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(img), layout.width);
  EXPECT_EQ(cairo_image_surface_get_height(img), layout.height);
  const Pixel box = pixel_at(img, layout.to_pixel({17.0, 7.0}));  // centre of the level-1 box: dark grey
  EXPECT_LT(box.r, 120);
  EXPECT_NEAR(box.r, box.g, 8);
  EXPECT_NEAR(box.g, box.b, 8);
  const Pixel free_cell = pixel_at(img, layout.to_pixel({5.0, 11.5}));  // empty ground stays white
  EXPECT_GT(free_cell.r + free_cell.g + free_cell.b, 3 * 240);
  cairo_surface_destroy(img);
}

TEST_F(FiguresTest, TerrainSvgAndNoPaths) {
  const std::string svg = file("terrain.svg");
  draw_terrain_figure(svg, tiny_terrain(), tiny_paths(), 2);
  ASSERT_TRUE(fs::exists(svg));
  EXPECT_NE(read_all(svg).find("<svg"), std::string::npos);

  const std::string png = file("terrain_empty.png");
  draw_terrain_figure(png, tiny_terrain(), PathLibrary{}, 0);
  EXPECT_GT(fs::file_size(png), 0u);
}

TEST_F(FiguresTest, TerrainFigureHasALegendRightOfThePlot) {
  const CurriculumTerrain ct = tiny_terrain();
  const std::string png = file("terrain_legend.png");
  draw_terrain_figure(png, ct, tiny_paths(), 10);
  const FigureLayout layout = terrain_figure_layout(ct);
  const double plot_right = layout.to_pixel({ct.terrain.bounds.max_x, 0.0}).x();
  const double plot_top = layout.to_pixel({0.0, ct.terrain.bounds.max_y}).y();
  EXPECT_GT(layout.width - plot_right, 150.0);  // room for the legend's labels
  cairo_surface_t* img = cairo_image_surface_create_from_png(png.c_str());
  ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
  // Ink (frame, glyphs, labels) right of the plot, where nothing else is drawn.
  int inked = 0;
  for (int v = static_cast<int>(plot_top); v < static_cast<int>(plot_top) + 100 && v < layout.height; ++v)
    for (int u = static_cast<int>(plot_right) + 40; u < layout.width - 1; ++u) {
      const Pixel p = pixel_at(img, {u + 0.5, v + 0.5});
      inked += p.r + p.g + p.b < 3 * 200;
    }
  EXPECT_GT(inked, 200);
  cairo_surface_destroy(img);
}

TEST_F(FiguresTest, RolloutPngColours) {
  const Scenario sc = tiny_scenario();
  const Trajectory tr = straight_trajectory();
  const std::string png = file("rollout.png");
  draw_rollout_figure(png, sc, tr, 2.0);
  ASSERT_TRUE(fs::exists(png));
  ASSERT_GT(fs::file_size(png), 0u);

  const FigureLayout layout = rollout_figure_layout(sc, tr);
  // Bounds hold the rear of the first footprints (x = -0.45) and the moving box (x = 12.5), plus 1 m.
  EXPECT_LE(layout.world.min_x, -1.45);
  EXPECT_GE(layout.world.max_x, 13.5);
  EXPECT_LE(layout.world.min_y, -5.0);
  EXPECT_GE(layout.world.max_y, 5.0);
  cairo_surface_t* img = cairo_image_surface_create_from_png(png.c_str());
  ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(img), layout.width);
  EXPECT_EQ(cairo_image_surface_get_height(img), layout.height);

  for (const Vec2& centre : {Vec2{5.0, 4.0}, Vec2{5.0, -4.0}}) {
    const Pixel box = pixel_at(img, layout.to_pixel(centre));
    EXPECT_NEAR(box.r, box.g, 10) << centre.transpose();
    EXPECT_NEAR(box.g, box.b, 10) << centre.transpose();
    EXPECT_GT(box.r, 80) << centre.transpose();
    EXPECT_LT(box.r, 200) << centre.transpose();
  }
  const Pixel object = pixel_at(img, layout.to_pixel({2.5, 0.0}));
  EXPECT_LT(object.r + object.g + object.b, 3 * 60);
  const Pixel agent1 = pixel_at(img, layout.to_pixel({3.3, -1.0}));  // #1f77b4: blue dominates
  EXPECT_GT(agent1.b, agent1.r + 60);
  const Pixel agent2 = pixel_at(img, layout.to_pixel({3.3, 1.0}));  // #ff7f0e: red dominates
  EXPECT_GT(agent2.r, agent2.b + 100);
  const Pixel goal = pixel_at(img, layout.to_pixel({10.0, 0.0}));  // the goal star is red
  EXPECT_GT(goal.r, 180);
  EXPECT_LT(goal.g, 80);
  cairo_surface_destroy(img);
}

TEST_F(FiguresTest, RolloutSvgAndEmptyTrajectory) {
  const std::string svg = file("rollout.svg");
  draw_rollout_figure(svg, tiny_scenario(), straight_trajectory(), 0.0);
  EXPECT_NE(read_all(svg).find("<svg"), std::string::npos);

  const std::string png = file("rollout_empty.png");
  draw_rollout_figure(png, tiny_scenario(), Trajectory{}, 1.0);
  EXPECT_GT(fs::file_size(png), 0u);
}

TEST_F(FiguresTest, ATinySnapshotPeriodDrawsEverySampleAndEnds) {
  // The next footprint time is found in one step: a period of 1e-12 s once took ~t / period additions.
  const auto t0 = std::chrono::steady_clock::now();
  const std::string tiny = file("tiny_period.svg");
  draw_rollout_figure(tiny, tiny_scenario(), straight_trajectory(), 1e-12);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_NE(read_all(tiny).find("<svg"), std::string::npos);
}

TEST_F(FiguresTest, UnsupportedExtensionIsUserError) {
  const std::string jpg = file("terrain.jpg");
  try {
    draw_terrain_figure(jpg, tiny_terrain(), tiny_paths(), 3);
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find(jpg), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(jpg));
  EXPECT_THROW(draw_rollout_figure(file("rollout.jpg"), tiny_scenario(), straight_trajectory(), 1.0), UserError);
  EXPECT_THROW(draw_rollout_figure(file("rollout"), tiny_scenario(), straight_trajectory(), 1.0), UserError);
}

TEST_F(FiguresTest, UnwritablePathIsUserError) {
  const std::string missing = (dir_ / "no_such_dir").string();
  for (const std::string name : {"/fig.png", "/fig.svg"}) {
    const std::string path = missing + name;
    try {
      draw_rollout_figure(path, tiny_scenario(), straight_trajectory(), 1.0);
      FAIL() << "expected a UserError for " << path;
    } catch (const UserError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("cannot write '" + path + "': "), std::string::npos) << msg;
    }
    EXPECT_THROW(draw_terrain_figure(path, tiny_terrain(), tiny_paths(), 3), UserError) << path;
  }
}

}  // namespace
}  // namespace tandem
