#include "deploy/sim_trial.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "env/episode_source.h"
#include "scenarios/scenario.h"
#include "support/scenarios.h"
#include "support/test_config.h"

namespace tandem {
namespace {

struct Sim {
  Sim(const Config& c, const std::string& scenario) : Sim(c, load_scenario(testing::repo_path(scenario))) {}
  Sim(const Config& c, const Scenario& scenario)
      : cfg(c),
        source(std::make_shared<const ScenarioSource>(cfg, scenario)),
        env(cfg, source, compile_world_model(source->world_spec(cfg)), 0, 3),
        obs(env.obs_dim()) {
    env.set_auto_reset(false);
    env.reset(obs.data());
  }
  Config cfg;
  std::shared_ptr<const EpisodeSource> source;
  CarryEnv env;
  std::vector<float> obs;
};

TEST(RayBox, HitsTheSideOrTheTop) {
  // From (0, 0, 1) to (2, 0, 0) a tall box with x in [0.75, 1.25] is entered through its side at t = 0.375.
  auto side = ray_box({0, 0, 1}, {2, 0, 0}, Box{1.0, 0.0, 0.5, 0.5, 2.0, 0.0});
  ASSERT_TRUE(side.has_value());
  EXPECT_NEAR(side->t, 0.375, 1e-12);
  EXPECT_FALSE(side->top);
  // From (0, 0, 1) to (1, 0, 0) a box with x in [0.3, 0.9], 0.5 high, is entered through its top at t = 0.5.
  auto top = ray_box({0, 0, 1}, {1, 0, 0}, Box{0.6, 0.0, 0.6, 0.6, 0.5, 0.0});
  ASSERT_TRUE(top.has_value());
  EXPECT_NEAR(top->t, 0.5, 1e-12);
  EXPECT_TRUE(top->top);
  EXPECT_FALSE(ray_box({0, 0, 1}, {1, 0, 0}, Box{0.6, 2.0, 0.6, 0.6, 0.5, 0.0}).has_value());
}

TEST(OnboardSensing, TheOtherRobotOccludesAndIsSeen) {
  Sim s(testing::small_config(), "configs/scenarios/empty.yaml");
  OnboardSensing sensing(s.cfg, 1, true);
  sensing.reset(s.env.world());
  const SE2 b2 = s.env.world().base_pose(1);
  int behind = 0, on_body = 0, ground = 0;
  for (const HeightSample& h : sensing.scan(0, s.env.world(), {})) {
    const Vec2 w = sensing.world_from_odom()[0].transform({h.x, h.y});
    const Vec2 rel = b2.inverse_transform(w);  // in base 2's frame
    if (std::abs(rel.x()) < 0.2 && rel.y() > 0.35 && rel.y() < 1.3) ++behind;
    if (std::abs(h.z - s.cfg.deploy.sensing.robot_height) < 1e-6) ++on_body;
    if (h.z == 0.0f) ++ground;
  }
  EXPECT_EQ(behind, 0);  // the shadow of robot 2, seen from robot 1
  EXPECT_GT(on_body, 0);
  EXPECT_GT(ground, 1000);
  // Robot 2 sees the ground behind itself.
  int seen = 0;
  for (const HeightSample& h : sensing.scan(1, s.env.world(), {})) {
    const Vec2 rel = b2.inverse_transform(sensing.world_from_odom()[1].transform({h.x, h.y}));
    if (std::abs(rel.x()) < 0.2 && rel.y() > 0.35 && rel.y() < 1.3) seen += h.z == 0.0f;
  }
  EXPECT_GT(seen, 10);
}

TEST(DeployedTrial, PrivilegedPipelineAtZeroLatencyEqualsTheEnvsObservation) {
  Sim s(testing::small_config(), "configs/scenarios/boxes.yaml");
  DeployedTrial trial(s.cfg, s.source, Perception::kPrivileged, 0.0, 5);
  trial.reset(s.env);
  std::vector<float> deployed(s.env.obs_dim());
  for (int step = 0; step < 60; ++step) {
    trial.observe(s.env, deployed.data());
    for (int k = 0; k < s.env.obs_dim(); ++k)
      ASSERT_NEAR(deployed[k], s.obs[k], 1e-5) << "step " << step << " entry " << k;
    // A turning, partly saturated action.
    const std::array<float, 6> raw{0.5f, 0.1f * (step % 3), 0.9f, 0.5f, -0.2f, -1.0f};
    const std::array<float, 6> a = trial.act(s.env, raw.data());
    for (int k = 0; k < 6; ++k) EXPECT_FLOAT_EQ(a[k], std::clamp(raw[k], -0.8f, 0.8f));
    s.env.step(a.data(), s.obs.data());
  }
  EXPECT_EQ(trial.stats().stopped, 0);
  EXPECT_EQ(trial.stats().cells, trial.stats().cells_within);
}

TEST(DeployedTrial, WithTheTurnThePipelineTurnsTheFrameAndTheWorldTakesThePlainAction) {
  // The goal behind the object frame: the pipeline, not the simulated world, turns the frame. Against the training
  // env (which turns itself) fed the policy's own actions: the same observations, actions and world, step for step.
  const Scenario behind = load_scenario_from_string(testing::kGoalBehind, "behind.yaml");
  Config cfg = testing::small_config();
  cfg.observation.turn = true;
  Sim s(cfg, behind), ref(cfg, behind);
  DeployedTrial trial(s.cfg, s.source, Perception::kPrivileged, 0.0, 5);
  trial.reset(s.env);
  EXPECT_FALSE(s.env.turned());
  ASSERT_TRUE(ref.env.turned());
  std::vector<float> deployed(s.env.obs_dim());
  for (int step = 0; step < 30; ++step) {
    trial.observe(s.env, deployed.data());
    EXPECT_GT(deployed[ObsLayout::kCommand], 0.9f) << "step " << step;
    for (int k = 0; k < s.env.obs_dim(); ++k)
      ASSERT_NEAR(deployed[k], ref.obs[k], 1e-5) << "step " << step << " entry " << k;
    const std::array<float, 6> raw{0.4f, 0.1f, 0.3f, 0.4f, -0.1f, -0.2f};
    const std::array<float, 6> a = trial.act(s.env, raw.data());
    s.env.step(a.data(), s.obs.data());
    ref.env.step(raw.data(), ref.obs.data());
    for (int k = 0; k < 6; ++k) ASSERT_FLOAT_EQ(s.env.applied_action()[k], ref.env.applied_action()[k]);
  }
  EXPECT_NEAR(s.env.world().object_pose().x, ref.env.world().object_pose().x, 1e-9);
  // Forward in the turned frame is world +x: toward the goal, which lies behind the plain frame.
  EXPECT_GT(s.env.world().object_pose().x, 0.3);
}

TEST(DeployedTrial, OnboardPipelineSeesTheBoxesAndDelaysItsInputs) {
  Sim s(testing::small_config(), "configs/scenarios/boxes.yaml");
  DeployedTrial trial(s.cfg, s.source, Perception::kOnboard, 0.1, 5);
  trial.reset(s.env);
  std::vector<float> obs(s.env.obs_dim());
  int stopped = 0;
  for (int step = 0; step < 40; ++step) {
    trial.observe(s.env, obs.data());
    for (const float v : obs) ASSERT_TRUE(std::isfinite(v));
    const std::array<float, 6> raw{0.3f, 0.0f, 0.0f, 0.3f, 0.0f, 0.0f};
    const std::array<float, 6> a = trial.act(s.env, raw.data());
    stopped += a[0] == 0.0f;
    s.env.step(a.data(), s.obs.data());
  }
  EXPECT_EQ(stopped, 2);  // nothing arrives during the first 100 ms
  const DeployStats& st = trial.stats();
  EXPECT_GT(static_cast<double>(st.cells_within) / st.cells, 0.85);
  EXPECT_LT(st.max_position_error, 0.1);
  // The map: 100 ms late, plus up to one 5 Hz period less one 50 ms decision since its scan.
  EXPECT_NEAR(st.max_age, 0.1 + 0.15, 1e-6);
}

/// The small config with the motion channel (dz against 1 s ago).
Config motion_config() {
  Config c = testing::small_config();
  c.observation.motion = true;
  c.observation.motion_delay_s = 1.0;
  return c;
}

/// The largest |dz| of an observation's motion channel.
float max_abs_dz(const ObsLayout& l, const float* obs) {
  float m = 0.0f;
  for (int k = 0; k < l.height_points(); ++k) m = std::max(m, std::abs(obs[l.motion_offset() + k]));
  return m;
}

TEST(DeployedTrial, PrivilegedMotionChannelEqualsTheEnvs) {
  Sim s(motion_config(), load_scenario_from_string(testing::kCrossingBox, "crossing.yaml"));
  DeployedTrial trial(s.cfg, s.source, Perception::kPrivileged, 0.0, 5);
  trial.reset(s.env);
  std::vector<float> deployed(s.env.obs_dim());
  float seen = 0.0f;
  for (int step = 0; step < 60; ++step) {
    trial.observe(s.env, deployed.data());
    for (int k = 0; k < s.env.obs_dim(); ++k)
      ASSERT_NEAR(deployed[k], s.obs[k], 1e-5) << "step " << step << " entry " << k;
    seen = std::max(seen, max_abs_dz(s.env.layout(), deployed.data()));
    const std::array<float, 6> still{};
    s.env.step(trial.act(s.env, still.data()).data(), s.obs.data());
  }
  EXPECT_FLOAT_EQ(seen, 1.0f);  // the box's full height where it arrived (or left) within the last second
}

TEST(DeployedTrial, OnboardMotionChannelIsQuietOnStaticBoxesAndSeesAMovingOne) {
  // The elevation maps of a second ago, read at the current points: static boxes cancel, the crossing box does not.
  const auto run = [](const Scenario& sc, float& largest, double& quiet_fraction) {
    Sim s(motion_config(), sc);
    DeployedTrial trial(s.cfg, s.source, Perception::kOnboard, 0.1, 5);
    trial.reset(s.env);
    std::vector<float> obs(s.env.obs_dim());
    const ObsLayout& l = s.env.layout();
    long quiet = 0, cells = 0;
    largest = 0.0f;
    for (int step = 0; step < 80; ++step) {
      trial.observe(s.env, obs.data());
      for (const float v : obs) ASSERT_TRUE(std::isfinite(v));
      if (step >= 30) {  // 1.5 s: past maps exist
        largest = std::max(largest, max_abs_dz(l, obs.data()));
        for (int k = 0; k < l.height_points(); ++k) quiet += std::abs(obs[l.motion_offset() + k]) < 0.1f;
        cells += l.height_points();
      }
      const std::array<float, 6> raw{0.2f, 0.0f, 0.0f, 0.2f, 0.0f, 0.0f};
      s.env.step(trial.act(s.env, raw.data()).data(), s.obs.data());
    }
    quiet_fraction = static_cast<double>(quiet) / cells;
  };
  float largest = 0.0f;
  double quiet = 0.0;
  run(load_scenario(testing::repo_path("configs/scenarios/boxes.yaml")), largest, quiet);
  EXPECT_GT(quiet, 0.97) << "static boxes read as moving";
  run(load_scenario_from_string(testing::kCrossingBox, "crossing.yaml"), largest, quiet);
  EXPECT_GT(largest, 0.8f) << "the crossing box was not seen moving";
}

}  // namespace
}  // namespace tandem
