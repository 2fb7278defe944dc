// The offscreen renderer: frames of a world at rest are not blank and show both robots' colours (both
// fidelities), the replay's state interpolates between samples, and a replay survives its files.
#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "render/egl_context.h"
#include "render/replay.h"
#include "sim/world.h"
#include "support/files.h"
#include "support/test_config.h"
#include "support/test_world.h"

namespace tandem {
namespace {

constexpr int kW = 96, kH = 64;

/// Why EGL cannot initialise here, or empty when it can.
std::string egl_problem() {
  try {
    EglContext ctx;
    return {};
  } catch (const UserError& e) {
    return e.what();
  }
}

/// A replay of the config's world standing at its qpos0 (object frame at the origin) for `samples` steps of
/// 0.05 s, with one box ahead of the system and one waypoint.
Replay resting_replay(const Config& cfg, int samples) {
  Replay r;
  r.scenario = "test";
  r.method = "none";
  r.world_mjcf = build_world_mjcf(testing::world_spec(cfg));
  r.bar_height = cfg.system.bar_height;
  r.R_wp = cfg.paths.R_wp;
  r.boxes = {Box{2.5, 0.0, 1.0, 1.0, 1.0, 0.0}};
  r.waypoints = {Vec2(1.5, 1.5)};
  const auto m = compile_mjcf_model(r.world_mjcf);
  for (int k = 0; k < samples; ++k)
    r.samples.push_back({0.05 * k, SE2{0.0, 0.0, 0.0}, 1, std::vector<double>(m->qpos0, m->qpos0 + m->nq), {}});
  return r;
}

struct FrameFacts {
  double variance = 0.0;  ///< of the grey level over the frame
  int robot1 = 0;         ///< pixels of robot 1's blue (0.12, 0.47, 0.71), shaded
  int robot2 = 0;         ///< pixels of robot 2's orange (1.0, 0.5, 0.05), shaded
};

FrameFacts facts(const std::vector<unsigned char>& rgb) {
  FrameFacts f;
  double sum = 0.0, sum2 = 0.0;
  const int n = static_cast<int>(rgb.size() / 3);
  for (int i = 0; i < n; ++i) {
    const double r = rgb[3 * i], g = rgb[3 * i + 1], b = rgb[3 * i + 2];
    const double grey = (r + g + b) / 3.0;
    sum += grey;
    sum2 += grey * grey;
    if (b > r + 40 && b > g + 15) ++f.robot1;
    if (r > g + 40 && g > b + 30) ++f.robot2;
  }
  f.variance = sum2 / n - (sum / n) * (sum / n);
  return f;
}

void expect_both_robots_seen(const Config& cfg) {
  const Replay replay = resting_replay(cfg, 3);
  RenderConfig rc = cfg.render;
  rc.camera_tau = 0.0;
  ReplayRenderer renderer(replay, rc, kW, kH);
  std::vector<unsigned char> rgb(kW * kH * 3);
  for (int k = 0; k < 3; ++k) {
    renderer.draw(0.05 * k, 0.05, rgb.data());
    const FrameFacts f = facts(rgb);
    EXPECT_GT(f.variance, 100.0) << "frame " << k << " is (nearly) uniform";
    EXPECT_GT(f.robot1, 10) << "frame " << k << ": robot 1's blue is missing";
    EXPECT_GT(f.robot2, 10) << "frame " << k << ": robot 2's orange is missing";
  }
}

TEST(ReplayRenderer, ReducedOrderFramesShowBothRobots) {
  if (const std::string why = egl_problem(); !why.empty()) GTEST_SKIP() << why;
  expect_both_robots_seen(testing::paper_config());
}

TEST(ReplayRenderer, FullBodyFramesShowBothRobots) {
  if (const std::string why = egl_problem(); !why.empty()) GTEST_SKIP() << why;
  Config cfg = testing::paper_config();
  cfg.locomotion.model = LocomotionFidelity::kFullBody;
  cfg.sim.dt = 0.005;
  expect_both_robots_seen(cfg);
}

TEST(ReplayState, InterpolatesBetweenSamplesAndClampsOutside) {
  const Config cfg = testing::paper_config();
  Replay r = resting_replay(cfg, 2);
  const auto m = compile_mjcf_model(r.world_mjcf);
  r.samples[1].qpos[0] += 1.0;  // base 1's x slide: +1 m over 0.05 s
  r.samples[1].object = SE2{0.5, 0.0, 0.2};
  std::vector<double> q(m->nq);
  SE2 obj;
  EXPECT_EQ(replay_state_at(r, m.get(), 0.0125, q.data(), &obj), 0);
  EXPECT_NEAR(q[0], m->qpos0[0] + 0.25, 1e-12);
  EXPECT_NEAR(obj.x, 0.125, 1e-12);
  EXPECT_NEAR(obj.yaw, 0.05, 1e-12);
  EXPECT_EQ(replay_state_at(r, m.get(), 7.0, q.data(), &obj), 1);
  EXPECT_NEAR(q[0], m->qpos0[0] + 1.0, 1e-12);
  replay_state_at(r, m.get(), -1.0, q.data(), &obj);
  EXPECT_NEAR(q[0], m->qpos0[0], 1e-12);
}

class ReplayFiles : public testing::TempDirTest {
 protected:
  ReplayFiles() : TempDirTest("tandem_replay") {}
};

TEST_F(ReplayFiles, RoundTripsAndRejectsAMissingDirectory) {
  Replay r = resting_replay(testing::paper_config(), 2);
  r.samples[1].moving = {Box{1.0, 2.0, 0.5, 0.6, 0.7, 0.3}};
  write_replay(dir_.string(), r);
  const Replay back = read_replay(dir_.string());
  EXPECT_EQ(back.world_mjcf, r.world_mjcf);
  ASSERT_EQ(back.samples.size(), 2u);
  EXPECT_EQ(back.samples[1].qpos, r.samples[1].qpos);
  ASSERT_EQ(back.samples[1].moving.size(), 1u);
  EXPECT_DOUBLE_EQ(back.samples[1].moving[0].yaw, 0.3);
  EXPECT_DOUBLE_EQ(back.boxes[0].x, 2.5);
  EXPECT_THROW(read_replay(file("nowhere")), UserError);
}

}  // namespace
}  // namespace tandem
