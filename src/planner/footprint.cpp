#include "planner/footprint.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace tandem {
namespace {

/// Projection interval of a rectangle's corners on `axis`.
std::pair<double, double> project(const std::array<Vec2, 4>& corners, const Vec2& axis) {
  double lo = corners[0].dot(axis), hi = lo;
  for (int k = 1; k < 4; ++k) {
    const double t = corners[k].dot(axis);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  return {lo, hi};
}

}  // namespace

SystemGeometry SystemGeometry::from_config(const SystemConfig& cfg, double L, double margin) {
  TANDEM_CHECK(L > 0.0 && margin >= 0.0, "system geometry needs L > 0 and margin >= 0");
  SystemGeometry g;
  g.L = L;
  g.base_length = cfg.base_length;
  g.base_width = cfg.base_width;
  g.base_bottom = cfg.base_height - 0.5 * cfg.base_thickness;
  g.bar_radius = cfg.bar_radius;
  g.bar_bottom = cfg.bar_height - cfg.bar_radius;
  g.margin = margin;
  return g;
}

OrientedRect OrientedRect::of_box(const Box& b) { return {{b.x, b.y}, 0.5 * b.size_x, 0.5 * b.size_y, b.yaw}; }

std::array<Vec2, 4> OrientedRect::corners() const {
  const Vec2 ax = rotate({half_x, 0.0}, yaw), ay = rotate({0.0, half_y}, yaw);
  return {centre + ax + ay, centre - ax + ay, centre - ax - ay, centre + ax - ay};
}

bool OrientedRect::contains(const Vec2& p) const {
  const Vec2 local = rotate(p - centre, -yaw);
  return std::abs(local.x()) <= half_x && std::abs(local.y()) <= half_y;
}

bool rects_overlap(const OrientedRect& a, const OrientedRect& b) {
  const std::array<Vec2, 4> ca = a.corners(), cb = b.corners();
  for (const double yaw : {a.yaw, a.yaw + 0.5 * std::numbers::pi, b.yaw, b.yaw + 0.5 * std::numbers::pi}) {
    const Vec2 axis(std::cos(yaw), std::sin(yaw));
    const auto [a_lo, a_hi] = project(ca, axis);
    const auto [b_lo, b_hi] = project(cb, axis);
    if (a_hi < b_lo || b_hi < a_lo) return false;  // a separating axis
  }
  return true;
}

double segment_rect_distance(const Vec2& p, const Vec2& q, const OrientedRect& r) {
  // In the rectangle's frame the rectangle is [-hx, hx] x [-hy, hy].
  if (r.contains(p) || r.contains(q)) return 0.0;
  const Vec2 pl = rotate(p - r.centre, -r.yaw), ql = rotate(q - r.centre, -r.yaw);
  const OrientedRect local{{0.0, 0.0}, r.half_x, r.half_y, 0.0};
  const std::array<Vec2, 4> c = local.corners();
  double d = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const Vec2& e0 = c[k];
    const Vec2& e1 = c[(k + 1) % 4];
    if (segments_intersect(pl, ql, e0, e1)) return 0.0;
    d = std::min({d, point_segment_distance(e0, pl, ql), point_segment_distance(pl, e0, e1),
                  point_segment_distance(ql, e0, e1)});
  }
  return d;
}

std::array<SE2, 2> base_poses(const SystemConfiguration& q, double L) {
  const Vec2 p1 = q.object.transform({0.0, -0.5 * L}), p2 = q.object.transform({0.0, 0.5 * L});
  return {SE2{p1.x(), p1.y(), wrap_angle(q.object.yaw + q.psi_obj_base1)},
          SE2{p2.x(), p2.y(), wrap_angle(q.object.yaw + q.psi_obj_base2)}};
}

Contact system_collision(const SystemConfiguration& q, const SystemGeometry& g, const std::vector<Box>& boxes) {
  const std::array<SE2, 2> bases = base_poses(q, g.L);
  const double hx = 0.5 * g.base_length + g.margin, hy = 0.5 * g.base_width + g.margin;
  const OrientedRect rect1{bases[0].position(), hx, hy, bases[0].yaw};
  const OrientedRect rect2{bases[1].position(), hx, hy, bases[1].yaw};
  const double bar_clearance = g.bar_radius + g.margin;
  Contact first = Contact::kNone;
  for (const Box& b : boxes) {
    const OrientedRect box = OrientedRect::of_box(b);
    if (b.height > g.base_bottom) {
      if (rects_overlap(rect1, box)) return Contact::kBase1;  // base 1 first, whatever the box order
      if (rects_overlap(rect2, box)) first = Contact::kBase2;
    }
    if (first == Contact::kNone && b.height > g.bar_bottom &&
        segment_rect_distance(bases[0].position(), bases[1].position(), box) <= bar_clearance)
      first = Contact::kBar;
  }
  return first;
}

std::vector<Box> crop_to_height_map(const std::vector<Box>& boxes, const SE2& object, double H, double W) {
  TANDEM_CHECK(H > 0.0 && W > 0.0, "height-map extent must be positive");
  const OrientedRect area = height_map_area(object, H, W);
  std::vector<Box> out;
  for (const Box& b : boxes)
    if (rects_overlap(area, OrientedRect::of_box(b))) out.push_back(b);
  return out;
}

}  // namespace tandem
