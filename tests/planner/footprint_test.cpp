#include "planner/footprint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/test_config.h"

namespace tandem {
namespace {

constexpr double kPi = std::numbers::pi;

/// The paper's system: L = 2, bases 0.9 x 0.5 at object y = -+1, base bottoms at 0.35 m, bar bottom 0.82 m.
SystemGeometry paper_geometry(double margin = 0.0) {
  return SystemGeometry::from_config(testing::paper_config().system, 2.0, margin);
}

Box box(double x, double y, double sx, double sy, double h = 1.0, double yaw = 0.0) { return {x, y, sx, sy, h, yaw}; }

TEST(Footprint, GeometryComesFromTheConfig) {
  const SystemGeometry g = paper_geometry(0.05);
  EXPECT_DOUBLE_EQ(g.L, 2.0);
  EXPECT_DOUBLE_EQ(g.base_bottom, 0.5 - 0.15);
  EXPECT_DOUBLE_EQ(g.bar_bottom, 0.85 - 0.03);
  EXPECT_DOUBLE_EQ(g.margin, 0.05);
}

TEST(Footprint, BasePosesSitOnTheBarEnds) {
  const SystemConfiguration q{SE2{1.0, 2.0, kPi / 2}, 0.3, -0.2};
  const auto b = base_poses(q, 2.0);
  // Object y-axis points along world -x when the object yaw is 90 deg: base 1 (object y = -1) is at x = 2.
  EXPECT_NEAR(b[0].x, 2.0, 1e-12);
  EXPECT_NEAR(b[0].y, 2.0, 1e-12);
  EXPECT_NEAR(b[1].x, 0.0, 1e-12);
  EXPECT_NEAR(b[0].yaw, kPi / 2 + 0.3, 1e-12);
  EXPECT_NEAR(b[1].yaw, kPi / 2 - 0.2, 1e-12);
}

TEST(Footprint, TouchingBoxCollidesAndAClearOneDoesNot) {
  const SystemConfiguration q;  // object at the origin, bases at (0, -1) and (0, 1), both yaw 0
  // Base 1 covers x in [-0.45, 0.45], y in [-1.25, -0.75].
  EXPECT_EQ(system_collision(q, paper_geometry(), {box(0.95, -1.0, 1.0, 1.0)}), Contact::kBase1);  // face to face
  EXPECT_EQ(system_collision(q, paper_geometry(), {box(1.0, -1.0, 1.0, 1.0)}), Contact::kNone);    // 5 cm gap
  EXPECT_EQ(system_collision(q, paper_geometry(0.06), {box(1.0, -1.0, 1.0, 1.0)}), Contact::kBase1);
  EXPECT_EQ(system_collision(q, paper_geometry(0.04), {box(1.0, -1.0, 1.0, 1.0)}), Contact::kNone);
  EXPECT_EQ(system_collision(q, paper_geometry(), {box(0.0, 1.7, 1.0, 1.0)}), Contact::kBase2);  // y from 1.2
}

TEST(Footprint, BarOnlyOverlapAndBoxesLowEnoughToPassUnder) {
  const SystemConfiguration q;
  // A thin post between the bases, on the bar's line: only the bar can hit it.
  EXPECT_EQ(system_collision(q, paper_geometry(), {box(0.0, 0.0, 0.2, 0.2)}), Contact::kBar);
  EXPECT_EQ(system_collision(q, paper_geometry(), {box(0.0, 0.0, 0.2, 0.2, 0.6)}), Contact::kNone);  // under the bar
  EXPECT_EQ(system_collision(q, paper_geometry(), {box(0.1, 0.0, 0.12, 0.2)}), Contact::kNone);  // 4 cm from the axis
  EXPECT_EQ(system_collision(q, paper_geometry(), {box(0.08, 0.0, 0.12, 0.2)}), Contact::kBar);  // 2 cm < radius 3 cm
  // A low box under base 1 touches neither the base (bottom 0.35 m) nor the bar.
  EXPECT_EQ(system_collision(q, paper_geometry(), {box(0.0, -1.0, 1.0, 1.0, 0.3)}), Contact::kNone);
  // Base 1 is reported before the bar, whatever the order of the boxes.
  EXPECT_EQ(system_collision(q, paper_geometry(), {box(0.0, 0.0, 0.2, 0.2), box(0.0, -1.0, 0.2, 0.2)}),
            Contact::kBase1);
}

TEST(Footprint, RelativeYawTurnsTheBaseFootprint) {
  // A box whose near face is at x = 0.3: base 1 facing +x (half length 0.45) reaches it, turned by 90 deg
  // (half width 0.25) it does not.
  const std::vector<Box> boxes = {box(0.6, -1.0, 0.6, 0.6)};
  EXPECT_EQ(system_collision({SE2{}, 0.0, 0.0}, paper_geometry(), boxes), Contact::kBase1);
  EXPECT_EQ(system_collision({SE2{}, kPi / 2, 0.0}, paper_geometry(), boxes), Contact::kNone);
}

TEST(Footprint, SeparatingAxisOfARotatedBox) {
  // A unit square turned by 45 deg centred at (1.2, 1.2): its bounding box [0.49, 1.91]^2 overlaps the unit
  // square at the origin's [-0.5, 0.5]^2, but its nearest corner lies at (0.49, 0.49) + ... on the diagonal
  // x + y = 2.4 - 0.707 = 1.69 > 1 = the square's corner: separated.
  const OrientedRect a{{0.0, 0.0}, 0.5, 0.5, 0.0};
  EXPECT_FALSE(rects_overlap(a, {{1.2, 1.2}, 0.5, 0.5, kPi / 4}));
  EXPECT_TRUE(rects_overlap(a, {{0.8, 0.8}, 0.5, 0.5, kPi / 4}));  // 1.6 - 0.707 = 0.89 < 1
  EXPECT_TRUE(rects_overlap(a, {{0.0, 0.0}, 0.1, 0.1, 0.3}));      // inside
}

TEST(Footprint, SegmentToRectangleDistances) {
  const OrientedRect r{{1.0, 0.0}, 0.5, 0.5, 0.0};
  EXPECT_NEAR(segment_rect_distance({0.0, -1.0}, {0.0, 1.0}, r), 0.5, 1e-12);
  EXPECT_EQ(segment_rect_distance({0.0, 0.0}, {2.0, 0.1}, r), 0.0);  // crosses it
  EXPECT_EQ(segment_rect_distance({1.1, 0.1}, {3.0, 3.0}, r), 0.0);  // starts inside
  const OrientedRect corner{{1.0, 2.0}, 0.5, 0.5, 0.0};              // nearest: its corner (0.5, 1.5) to the end (0, 1)
  EXPECT_NEAR(segment_rect_distance({0.0, -1.0}, {0.0, 1.0}, corner), std::sqrt(0.5), 1e-12);
  const OrientedRect turned{{0.0, 2.0}, 0.5, 0.5, kPi / 4};  // its lowest corner at y = 2 - 0.707
  EXPECT_NEAR(segment_rect_distance({0.0, -1.0}, {0.0, 1.0}, turned), 1.0 - std::sqrt(0.5), 1e-12);
}

TEST(Footprint, CropKeepsOnlyBoxesTheHeightMapCovers) {
  // H = 4 along object x, W = 6 along object y.
  const std::vector<Box> boxes = {box(2.4, 0.0, 1.0, 1.0), box(2.6, 0.0, 1.0, 1.0), box(0.0, 3.4, 1.0, 1.0),
                                  box(0.0, 3.6, 1.0, 1.0)};
  const std::vector<Box> ahead = crop_to_height_map(boxes, SE2{}, 4.0, 6.0);
  ASSERT_EQ(ahead.size(), 2u);
  EXPECT_EQ(ahead[0].x, 2.4);
  EXPECT_EQ(ahead[1].y, 3.4);
  // Turned by 90 deg the area spans x in [-3, 3] and y in [-2, 2].
  const std::vector<Box> turned = crop_to_height_map(boxes, SE2{0.0, 0.0, kPi / 2}, 4.0, 6.0);
  ASSERT_EQ(turned.size(), 2u);
  EXPECT_EQ(turned[0].x, 2.4);
  EXPECT_EQ(turned[1].x, 2.6);
}

}  // namespace
}  // namespace tandem
