#include "render/renderer.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "sim/world.h"

namespace tandem {

namespace {

/// The geom group the hidden box slots go to (mjvOption shows groups 0-2 by default).
constexpr int kHiddenGroup = 5;
/// Smallest extent given to the scene [m], so that a short rollout still gets a sensible depth range.
constexpr double kMinSceneExtent = 5.0;
/// Half thickness of a waypoint disc [m] and radius of its post and of the axis arrows.
constexpr double kDiscHalfHeight = 0.004, kPostRadius = 0.025, kAxisWidth = 0.04;

/// A decor geom appended to the scene (skipped when the scene is full).
mjvGeom* add_geom(mjvScene& scn, int type, const mjtNum size[3], const mjtNum pos[3], const mjtNum mat[9],
                  const double rgba[4]) {
  if (scn.ngeom >= scn.maxgeom) return nullptr;
  mjvGeom* g = scn.geoms + scn.ngeom++;
  const float c[4] = {static_cast<float>(rgba[0]), static_cast<float>(rgba[1]), static_cast<float>(rgba[2]),
                      static_cast<float>(rgba[3])};
  mjv_initGeom(g, type, size, pos, mat, c);
  g->category = mjCAT_DECOR;
  return g;
}

void yaw_matrix(double yaw, mjtNum mat[9]) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const mjtNum m[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
  std::copy(m, m + 9, mat);
}

void add_box(mjvScene& scn, const Box& b, const double rgba[4]) {
  const mjtNum size[3] = {0.5 * b.size_x, 0.5 * b.size_y, 0.5 * b.height};
  const mjtNum pos[3] = {b.x, b.y, 0.5 * b.height};
  mjtNum mat[9];
  yaw_matrix(b.yaw, mat);
  add_geom(scn, mjGEOM_BOX, size, pos, mat, rgba);
}

}  // namespace

ReplayRenderer::ReplayRenderer(const Replay& replay, const RenderConfig& cfg, int width, int height)
    : replay_(replay), cfg_(cfg), width_(width), height_(height) {
  TANDEM_CHECK(!replay.samples.empty(), "empty replay");
  const auto prototype = compile_mjcf_model(replay.world_mjcf);
  if (static_cast<int>(replay.samples[0].qpos.size()) != prototype->nq)
    throw UserError(fmt::format("the replay's qpos holds {} numbers, its world.xml model {}",
                                replay.samples[0].qpos.size(), prototype->nq));
  m_ = mj_copyModel(nullptr, prototype.get());
  m_->vis.global.offwidth = std::max(m_->vis.global.offwidth, width);
  m_->vis.global.offheight = std::max(m_->vis.global.offheight, height);
  // The box slots are posed by the physics (parked ones 10 km away); the replay's boxes are drawn as decor.
  for (int g = 0; g < m_->ngeom; ++g)
    if (m_->body_mocapid[m_->geom_bodyid[g]] >= 0) m_->geom_group[g] = kHiddenGroup;
  // The scene's extent: the boxes, the waypoints and the object's path, not the parked slots.
  double lo[2] = {replay.samples[0].object.x, replay.samples[0].object.y}, hi[2] = {lo[0], lo[1]};
  const auto grow = [&](double x, double y) {
    lo[0] = std::min(lo[0], x), lo[1] = std::min(lo[1], y);
    hi[0] = std::max(hi[0], x), hi[1] = std::max(hi[1], y);
  };
  for (const ReplaySample& s : replay.samples) grow(s.object.x, s.object.y);
  for (const Vec2& w : replay.waypoints) grow(w.x(), w.y());
  for (const Box& b : replay.boxes) grow(b.x, b.y);
  m_->stat.center[0] = 0.5 * (lo[0] + hi[0]);
  m_->stat.center[1] = 0.5 * (lo[1] + hi[1]);
  m_->stat.center[2] = 0.5 * replay.bar_height;
  m_->stat.extent = std::max(kMinSceneExtent, 0.5 * std::hypot(hi[0] - lo[0], hi[1] - lo[1]) + cfg.camera_distance);
  d_ = mj_makeData(m_);

  mjv_defaultScene(&scn_);
  mjv_defaultCamera(&cam_);
  mjv_defaultOption(&opt_);
  mjr_defaultContext(&con_);
  opt_.geomgroup[kHiddenGroup] = 0;
  std::size_t moving = 0;
  for (const ReplaySample& s : replay.samples) moving = std::max(moving, s.moving.size());
  const int decor = static_cast<int>(replay.boxes.size() + moving + 2 * replay.waypoints.size()) + 3;
  mjv_makeScene(m_, &scn_, m_->ngeom + decor + 64);
  mjr_makeContext(m_, &con_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.offWidth < width || con_.offHeight < height)
    throw UserError("cannot render: the offscreen buffer is smaller than the requested frame size");
  cam_.type = mjCAMERA_FREE;
  cam_.distance = cfg.camera_distance;
  cam_.elevation = cfg.camera_elevation_deg;
  cam_.azimuth = cfg.camera_azimuth_deg;
}

ReplayRenderer::~ReplayRenderer() {
  mjr_freeContext(&con_);
  mjv_freeScene(&scn_);
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void ReplayRenderer::add_decor(const SE2& object, int sample) {
  for (const Box& b : replay_.boxes) add_box(scn_, b, cfg_.box_rgba);
  for (const Box& b : replay_.samples[sample].moving) add_box(scn_, b, cfg_.box_rgba);
  const int next = replay_.samples[sample].next_waypoint;  // index into {start, waypoints...}
  for (std::size_t k = 0; k < replay_.waypoints.size(); ++k) {
    const Vec2& w = replay_.waypoints[k];
    const double* rgba = static_cast<int>(k) + 1 < next ? cfg_.reached_waypoint_rgba : cfg_.waypoint_rgba;
    // mjv_initGeom takes a cylinder's size as the model does: radius, half height.
    const mjtNum disc[3] = {replay_.R_wp, kDiscHalfHeight, 0.0};
    const mjtNum disc_pos[3] = {w.x(), w.y(), kDiscHalfHeight};
    const mjtNum post[3] = {kPostRadius, 0.5 * cfg_.waypoint_height, 0.0};
    const mjtNum post_pos[3] = {w.x(), w.y(), 0.5 * cfg_.waypoint_height};
    add_geom(scn_, mjGEOM_CYLINDER, disc, disc_pos, nullptr, rgba);
    if (cfg_.waypoint_height > 0.0) add_geom(scn_, mjGEOM_CYLINDER, post, post_pos, nullptr, rgba);
  }
  if (cfg_.axis_length <= 0.0) return;
  const double c = std::cos(object.yaw), s = std::sin(object.yaw), z = replay_.bar_height;
  const double axes[3][3] = {{c, s, 0.0}, {-s, c, 0.0}, {0.0, 0.0, 1.0}};
  const double colours[3][4] = {{0.9, 0.1, 0.1, 1.0}, {0.1, 0.8, 0.1, 1.0}, {0.1, 0.2, 0.9, 1.0}};
  for (int a = 0; a < 3; ++a) {
    mjvGeom* g = add_geom(scn_, mjGEOM_ARROW, nullptr, nullptr, nullptr, colours[a]);
    if (!g) return;
    mjv_makeConnector(g, mjGEOM_ARROW, kAxisWidth, object.x, object.y, z, object.x + cfg_.axis_length * axes[a][0],
                      object.y + cfg_.axis_length * axes[a][1], z + cfg_.axis_length * axes[a][2]);
  }
}

void ReplayRenderer::draw(double t, double dt, unsigned char* rgb) {
  SE2 object;
  const int sample = replay_state_at(replay_, m_, t, d_->qpos, &object);
  mj_fwdPosition(m_, d_);
  if (!camera_started_ || cfg_.camera_tau <= 0.0) {
    lookat_ = object.position();
    camera_started_ = true;
  } else {
    lookat_ += (1.0 - std::exp(-std::max(dt, 0.0) / cfg_.camera_tau)) * (object.position() - lookat_);
  }
  cam_.lookat[0] = lookat_.x();
  cam_.lookat[1] = lookat_.y();
  cam_.lookat[2] = cfg_.camera_lookat_height;
  mjv_updateScene(m_, d_, &opt_, nullptr, &cam_, mjCAT_ALL, &scn_);
  add_decor(object, sample);
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &scn_, &con_);
  mjr_readPixels(rgb, nullptr, viewport, &con_);
}

}  // namespace tandem
