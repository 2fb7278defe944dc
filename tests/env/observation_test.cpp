#include "env/observation.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <numbers>

#include "env/carry_env.h"
#include "scenarios/scenario.h"
#include "support/test_config.h"

namespace tandem {
namespace {

TEST(ObsLayout, PaperSizes) {
  const ObsLayout l = ObsLayout::from_config(testing::paper_config().observation);
  EXPECT_EQ(l.nx, 14);  // 4.0 m / 0.3 m -> 13 intervals, 14 points
  EXPECT_EQ(l.ny, 21);  // 6.0 m / 0.3 m -> 20 intervals, 21 points
  EXPECT_EQ(l.dim(), 19 + 14 * 21);
  EXPECT_EQ(static_cast<int>(l.names().size()), l.dim());
  EXPECT_EQ(l.names()[ObsLayout::kPsi2], "psi_obj_base2");
  EXPECT_EQ(l.names()[ObsLayout::kHeightMap + 21 + 2], "z[1,2]");
  // Centred and symmetric: first and last points mirror each other.
  EXPECT_NEAR(l.point_in_obj(0, 0).x(), -1.95, 1e-12);
  EXPECT_NEAR(l.point_in_obj(13, 20).x(), 1.95, 1e-12);
  EXPECT_NEAR(l.point_in_obj(0, 0).y(), -3.0, 1e-12);
  EXPECT_NEAR(l.point_in_obj(0, 10).y(), 0.0, 1e-12);
}

TEST(HeightMap, SeesABoxAheadAndTurnsWithTheObject) {
  const ObsLayout l = ObsLayout::from_config(testing::paper_config().observation);
  const Terrain t = make_terrain({Box{1.5, 0.0, 0.6, 0.6, 1.0, 0.0}}, Rect{-5, -5, 5, 5}, 0.1);
  std::vector<float> z(l.height_points());
  auto at = [&](const Vec2& p_obj) {
    // Index of the point nearest p_obj.
    const int i = static_cast<int>(std::lround(p_obj.x() / l.h_res + 0.5 * (l.nx - 1)));
    const int j = static_cast<int>(std::lround(p_obj.y() / l.h_res + 0.5 * (l.ny - 1)));
    return z[i * l.ny + j];
  };
  sample_height_map(l, SE2{0, 0, 0}, t, {}, z.data());
  EXPECT_FLOAT_EQ(at({1.35, 0.0}), 1.0f);  // the box centre is 1.5 m ahead along object x
  EXPECT_FLOAT_EQ(at({-1.35, 0.0}), 0.0f);
  // Turn the object by +90 degrees: world +x is now object -y.
  sample_height_map(l, SE2{0, 0, std::numbers::pi / 2}, t, {}, z.data());
  EXPECT_FLOAT_EQ(at({0.0, -1.5}), 1.0f);
  EXPECT_FLOAT_EQ(at({1.35, 0.0}), 0.0f);
  // A moving box counts as well.
  sample_height_map(l, SE2{0, 0, 0}, t, {Box{-1.5, 0.0, 0.6, 0.6, 0.7, 0.0}}, z.data());
  EXPECT_FLOAT_EQ(at({-1.35, 0.0}), 0.7f);
}

TEST(HeightMap, ReadsReliefAsRelativeHeightsAsCliffsOrNotAtAll) {
  ObsLayout l = ObsLayout::from_config(testing::paper_config().observation);
  EXPECT_EQ(l.relief, ReliefView::kCliffs) << "configs/paper.yaml's default";
  l.relief = ReliefView::kHeights;
  // A 0.3 m landing under the object's first metre ahead and a box beyond it.
  const Terrain t = make_terrain({Box{2.5, 0.0, 0.6, 0.6, 1.0, 0.0}}, Rect{-5, -5, 5, 5}, 0.1,
                                 {landing_slab({0.5, 0.0, 0.0, 2.0, 6.0, 0.3})}, 0.2);
  std::vector<float> z(l.height_points());
  auto at = [&](const Vec2& p_obj) {
    const int i = static_cast<int>(std::lround(p_obj.x() / l.h_res + 0.5 * (l.nx - 1)));
    const int j = static_cast<int>(std::lround(p_obj.y() / l.h_res + 0.5 * (l.ny - 1)));
    return z[i * l.ny + j];
  };
  sample_height_map(l, SE2{-1.0, 0, 0}, t, {}, z.data());  // on the floor: heights as they are
  EXPECT_FLOAT_EQ(at({1.35, 0.0}), 0.3f);
  EXPECT_FLOAT_EQ(at({-1.35, 0.0}), 0.0f);
  sample_height_map(l, SE2{0.5, 0, 0}, t, {}, z.data());  // on the landing: it reads 0, the floor below -0.3
  EXPECT_FLOAT_EQ(at({0.0, 0.0}), 0.0f);
  EXPECT_FLOAT_EQ(at({-1.65, 0.0}), -0.3f);
  EXPECT_FLOAT_EQ(at({1.95, 0.0}), 0.7f);  // the box 1 m high on the floor, seen from 0.3 m up
  ObsLayout blind = l;
  blind.relief = ReliefView::kNone;  // the boxes alone, as they are
  sample_height_map(blind, SE2{0.5, 0, 0}, t, {}, z.data());
  EXPECT_FLOAT_EQ(at({0.0, 0.0}), 0.0f);
  EXPECT_FLOAT_EQ(at({1.95, 0.0}), 1.0f);
  // cliffs: the landing's 0.3 m edges (above max_step 0.2) read as obstacles, its top and the floor as floor.
  ObsLayout cliffs = l;
  cliffs.relief = ReliefView::kCliffs;
  sample_height_map(cliffs, SE2{0.5, 0, 0}, t, {}, z.data());
  EXPECT_FLOAT_EQ(at({0.0, 0.0}), 0.0f);                // on the landing
  EXPECT_FLOAT_EQ(at({-1.05, 0.0}), kCliffMarkHeight);  // its edge at world x = -0.5: the cell at -0.55
  EXPECT_FLOAT_EQ(at({-1.35, 0.0}), 0.0f);              // the floor beyond
  EXPECT_FLOAT_EQ(at({1.95, 0.0}), 1.0f);               // the box as it is
}

TEST(HeightMap, AugmentationIsOffWhenItsKnobsAreZeroAndShowsTheBarWhenCertain) {
  ObservationConfig cfg = testing::paper_config().observation;
  const ObsLayout l = ObsLayout::from_config(cfg);
  cfg.noise_height = 0.0;
  cfg.height_outlier_prob = 0.0;
  cfg.bar_artifact_prob = 0.0;
  std::vector<float> z(l.height_points(), 0.0f);
  std::mt19937 rng(1);
  augment_height_map(l, cfg, 1.0, 2.0, rng, z.data());
  for (float h : z) ASSERT_EQ(h, 0.0f);
  cfg.bar_artifact_prob = 1.0;
  augment_height_map(l, cfg, 1.0, 2.0, rng, z.data());
  int raised = 0;
  for (float h : z) raised += h > 0.0f;
  EXPECT_EQ(raised, 7);  // the cells with |y| <= L/2 = 1.0 m at 0.3 m spacing: y = -0.9 ... 0.9
}

TEST(MappoAgentSlices, AreTheAgentsNamedHalvesOfTheObservation) {
  const ObsLayout l = ObsLayout::from_config(testing::paper_config().observation);
  const std::vector<std::string> names = l.names();
  const std::vector<AgentSlice> agents = mappo_agent_slices(l);
  ASSERT_EQ(agents.size(), 2u);
  for (int a = 0; a < 2; ++a) {
    const int b = a + 1;
    std::vector<std::string> want = {"v_obj_in_obj.vx", "v_obj_in_obj.vy", "v_obj_in_obj.wz", "c_obj.x", "c_obj.y"};
    for (const char* k : {"vx", "vy", "wz"}) want.push_back(fmt::format("v_base{}_in_obj.{}", b, k));
    want.push_back(fmt::format("psi_obj_base{}", b));
    for (int i = 0; i < 14; ++i)
      for (int j = a == 0 ? 0 : 10; j <= (a == 0 ? 10 : 20); ++j) want.push_back(fmt::format("z[{},{}]", i, j));
    ASSERT_EQ(want.size(), 163u);
    ASSERT_EQ(agents[a].obs_indices.size(), want.size()) << "agent " << b;
    for (std::size_t p = 0; p < want.size(); ++p) EXPECT_EQ(names[agents[a].obs_indices[p]], want[p]) << "agent " << b;
    EXPECT_EQ(agents[a].action_indices, (std::vector<int>{3 * a, 3 * a + 1, 3 * a + 2}));
  }
  // An even number of columns splits without a shared one.
  ObsLayout even = l;
  even.ny = 20;
  const std::vector<AgentSlice> halves = mappo_agent_slices(even);
  EXPECT_EQ(halves[0].obs_indices.size(), 9u + 14 * 10);
  EXPECT_EQ(halves[1].obs_indices[9], ObsLayout::kHeightMap + 10);
}

TEST(MappoAgentSlices, PickEachAgentsOwnQuantitiesFromARealObservation) {
  // A yawed start with a tall box on the object's -y side (agent 1's) and a low one on its +y side (agent 2's).
  const char* two_boxes = R"(
name: two_boxes
duration_s: 20
start: {x: 0.0, y: 0.0, yaw_deg: 30.0}
waypoints: [[4.0, 3.0], [8.0, 5.0]]
obstacles:
  - {x: 1.5, y: -2.0, size_x: 0.6, size_y: 0.6, height: 0.8}
  - {x: -2.0, y: 1.0, size_x: 0.6, size_y: 0.6, height: 0.4}
)";
  const Config cfg = testing::small_config();  // noise off: the observation is the state itself
  const auto source =
      std::make_shared<const ScenarioSource>(cfg, load_scenario_from_string(two_boxes, "two_boxes.yaml"));
  CarryEnv env(cfg, source, compile_world_model(source->world_spec(cfg)), 0, 1);
  env.set_auto_reset(false);
  std::vector<float> obs(env.obs_dim());
  env.reset(obs.data());
  const float action[] = {0.3f, 0.1f, 0.2f, 0.2f, -0.1f, -0.3f};  // different base twists
  for (int k = 0; k < 15; ++k) env.step(action, obs.data());

  const ObsLayout& l = env.layout();
  const World& w = env.world();
  const SE2 object = w.object_pose();
  const Twist2 v_obj = w.object_twist_in_world().expressed_in_rotated(object.yaw);
  ASSERT_EQ(env.next_waypoint(), 1);
  const Vec2 command = rotate(env.episode().path[1] - object.position(), -object.yaw).normalized();
  std::vector<float> z(l.height_points());
  sample_height_map(l, object, source->terrain(), {}, z.data());
  const std::vector<AgentSlice> agents = mappo_agent_slices(l);
  const int columns = (l.ny + 1) / 2;
  for (int a = 0; a < 2; ++a) {
    std::vector<float> local;
    for (int idx : agents[a].obs_indices) local.push_back(obs[idx]);
    const Twist2 v_base = w.base_twist_in_world(a).expressed_in_rotated(object.yaw);
    const double expected[] = {v_obj.vx,    v_obj.vy,    v_obj.wz,
                               command.x(), command.y(), v_base.vx,
                               v_base.vy,   v_base.wz,   wrap_angle(w.base_pose(a).yaw - object.yaw)};
    for (int p = 0; p < 9; ++p) EXPECT_NEAR(local[p], expected[p], 1e-5) << "agent " << a + 1 << ", entry " << p;
    EXPECT_GT(std::abs(v_base.vx) + std::abs(v_base.vy) + std::abs(v_base.wz), 0.05) << "the bases move";
    double highest = 0.0;
    for (int i = 0; i < l.nx; ++i)
      for (int c = 0; c < columns; ++c) {
        const int j = a == 0 ? c : l.ny - columns + c;
        const double y = l.point_in_obj(i, j).y();
        EXPECT_TRUE(a == 0 ? y <= 1e-9 : y >= -1e-9) << "agent " << a + 1 << " sees its own half, y = " << y;
        EXPECT_EQ(local[9 + i * columns + c], z[i * l.ny + j]) << "agent " << a + 1 << " z[" << i << "," << j << "]";
        highest = std::max(highest, static_cast<double>(local[9 + i * columns + c]));
      }
    EXPECT_NEAR(highest, a == 0 ? 0.8 : 0.4, 1e-6) << "agent " << a + 1 << " sees the box on its side only";
  }
  // The two agents differ exactly in what is theirs.
  EXPECT_NE(obs[agents[0].obs_indices[5]], obs[agents[1].obs_indices[5]]);
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

TEST(MirrorMaps, AreInvolutionsWithTheDocumentedEntries) {
  const ObsLayout layout = ObsLayout::from_config(testing::paper_config().observation);
  const SignedPermutation M_o = mirror_observation_map(layout), M_a = mirror_action_map();
  ASSERT_EQ(M_o.size(), layout.dim());
  EXPECT_TRUE(M_o.is_involution());
  EXPECT_TRUE(M_a.is_involution());
  std::vector<float> o(layout.dim()), m(layout.dim()), back(layout.dim());
  for (int i = 0; i < layout.dim(); ++i) o[i] = static_cast<float>(i + 1);
  M_o.apply(o.data(), m.data());
  // 0, 3 keep; 1, 2, 4 flip; (5,6,7) <-> (8,-9,-10); (11,12,13) <-> (14,-15,-16); 17 <-> -18.
  const std::vector<float> head = {1, -2, -3, 4, -5, 9, -10, -11, 6, -7, -8, 15, -16, -17, 12, -13, -14, -19, -18};
  for (int i = 0; i < 19; ++i) EXPECT_EQ(m[i], head[i]) << "entry " << i;
  // Height point (i, j) <-> (i, ny - 1 - j): 19 + 21 i + j <-> 19 + 21 i + (20 - j).
  EXPECT_EQ(m[19 + 21 * 3 + 2], o[19 + 21 * 3 + 18]);
  EXPECT_EQ(m[19 + 21 * 0 + 10], o[19 + 10]);  // the centre column maps onto itself
  M_o.apply(m.data(), back.data());
  EXPECT_EQ(back, o);
  const std::array<float, 6> a = {1, 2, 3, 4, 5, 6};
  std::array<float, 6> am{};
  M_a.apply(a.data(), am.data());
  EXPECT_EQ(am, (std::array<float, 6>{4, -5, -6, 1, -2, -3}));
}

TEST(TurnMaps, HaveTheDocumentedEntriesAndTurningTwiceIsTheIdentity) {
  ObservationConfig oc = testing::paper_config().observation;
  oc.motion = true;
  oc.waypoint_distance = true;
  const ObsLayout layout = ObsLayout::from_config(oc);
  const SignedPermutation T_o = turn_observation_map(layout), T_a = turn_action_map();
  ASSERT_EQ(T_o.size(), layout.dim());
  EXPECT_TRUE(T_o.is_involution());  // the permutation part; psi's shift by pi is added by turn_observation
  EXPECT_TRUE(T_a.is_involution());
  std::vector<float> o(layout.dim()), m(layout.dim()), back(layout.dim());
  for (int i = 0; i < layout.dim(); ++i) o[i] = static_cast<float>(i + 1);
  o[ObsLayout::kPsi1] = 0.5f;
  o[ObsLayout::kPsi2] = -2.5f;
  turn_observation(layout, T_o, o.data(), m.data());
  // 0, 1 flip, 2 keeps; 3, 4 flip; (5,6,7) <-> (-8,-9,10); (11,12,13) <-> (-14,-15,16).
  const std::vector<float> head = {-1, -2, 3, -4, -5, -9, -10, 11, -6, -7, 8, -15, -16, 17, -12, -13, 14};
  for (int i = 0; i < 17; ++i) EXPECT_EQ(m[i], head[i]) << "entry " << i;
  // psi_obj_base1' = psi_obj_base2 - pi wrapped: -2.5 - pi + 2 pi = 0.6416; psi_obj_base2' = 0.5 - pi = -2.6416.
  EXPECT_NEAR(m[ObsLayout::kPsi1], -2.5 + std::numbers::pi, 1e-6);
  EXPECT_NEAR(m[ObsLayout::kPsi2], 0.5 - std::numbers::pi, 1e-6);
  // Height point (i, j) <-> (13 - i, 20 - j), in both maps; d_wp keeps.
  EXPECT_EQ(m[19 + 21 * 3 + 2], o[19 + 21 * 10 + 18]);
  EXPECT_EQ(m[layout.motion_offset() + 21 * 3 + 2], o[layout.motion_offset() + 21 * 10 + 18]);
  EXPECT_EQ(m[layout.waypoint_distance_index()], o[layout.waypoint_distance_index()]);
  turn_observation(layout, T_o, m.data(), back.data());
  for (int i = 0; i < layout.dim(); ++i) EXPECT_NEAR(back[i], o[i], 1e-5) << "entry " << i;
  const std::array<float, 6> a = {1, 2, 3, 4, 5, 6};
  std::array<float, 6> at{};
  T_a.apply(a.data(), at.data());
  EXPECT_EQ(at, (std::array<float, 6>{-4, -5, 6, -1, -2, 3}));
}

TEST(TurnMaps, TheTurnedMapIsTheMapSeenFromTheTurnedFrame) {
  // The map is centred on the object, so turning the frame by pi reads the same cells in the opposite order.
  const ObsLayout l = ObsLayout::from_config(testing::paper_config().observation);
  const Terrain t =
      make_terrain({Box{1.5, 0.6, 0.6, 0.6, 1.0, 0.3}, Box{-1.2, -2.0, 0.9, 0.6, 0.5, -0.4}}, Rect{-5, -5, 5, 5}, 0.1);
  std::vector<float> o(l.dim(), 0.0f), turned(l.dim()), seen(l.dim(), 0.0f);
  sample_height_map(l, SE2{0.2, -0.1, 0.7}, t, {}, o.data() + ObsLayout::kHeightMap);
  sample_height_map(l, SE2{0.2, -0.1, 0.7 + std::numbers::pi}, t, {}, seen.data() + ObsLayout::kHeightMap);
  turn_observation(l, turn_observation_map(l), o.data(), turned.data());
  int occupied = 0;
  for (int k = ObsLayout::kHeightMap; k < l.dim(); ++k) {
    EXPECT_FLOAT_EQ(turned[k], seen[k]) << "height entry " << k;
    occupied += seen[k] > 0.0f;
  }
  EXPECT_GT(occupied, 5) << "the boxes are in view";
}

TEST(ObsLayout, TheMotionChannelFollowsTheHeightMapAndMirrorsWithIt) {
  ObservationConfig oc = testing::paper_config().observation;
  oc.motion = true;
  const ObsLayout l = ObsLayout::from_config(oc);
  EXPECT_EQ(l.dim(), 19 + 2 * 14 * 21);
  EXPECT_EQ(l.motion_offset(), 19 + 14 * 21);
  const std::vector<std::string> names = l.names();
  ASSERT_EQ(static_cast<int>(names.size()), l.dim());
  EXPECT_EQ(names[l.motion_offset() + 21 + 2], "dz[1,2]");
  const SignedPermutation m = mirror_observation_map(l);
  // dz point (1, 2) <-> (1, 18), as its height point.
  EXPECT_EQ(m.index[l.motion_offset() + 21 + 2], l.motion_offset() + 21 + 18);
  EXPECT_EQ(m.index[ObsLayout::kHeightMap + 21 + 2], ObsLayout::kHeightMap + 21 + 18);
  // MAPPO: each agent sees its own half of both maps, 9 + 2 x 154 entries.
  const auto agents = mappo_agent_slices(l);
  ASSERT_EQ(agents[0].obs_indices.size(), 9u + 2u * 154u);
  EXPECT_EQ(agents[0].obs_indices[9 + 154], l.motion_offset());
  EXPECT_EQ(agents[1].obs_indices.back(), l.dim() - 1);
}

TEST(ObsLayout, TheWaypointDistanceIsOneEntryAfterTheMapsThatMirrorsToItself) {
  ObservationConfig oc = testing::paper_config().observation;
  oc.motion = true;
  oc.waypoint_distance = true;
  const ObsLayout l = ObsLayout::from_config(oc);
  EXPECT_EQ(l.dim(), 19 + 2 * 14 * 21 + 1);
  EXPECT_EQ(l.waypoint_distance_index(), 19 + 2 * 14 * 21);
  EXPECT_EQ(l.names().back(), "d_wp");
  const SignedPermutation m = mirror_observation_map(l);
  EXPECT_EQ(m.index[l.waypoint_distance_index()], l.waypoint_distance_index());
  EXPECT_EQ(m.sign[l.waypoint_distance_index()], 1.0f);
  // MAPPO: both agents read d_wp, last.
  for (const AgentSlice& a : mappo_agent_slices(l)) {
    ASSERT_EQ(a.obs_indices.size(), 9u + 2u * 154u + 1u);
    EXPECT_EQ(a.obs_indices.back(), l.waypoint_distance_index());
  }
  oc.motion = false;
  EXPECT_EQ(ObsLayout::from_config(oc).waypoint_distance_index(), 19 + 14 * 21) << "right after z without dz";
}

TEST(ObsLayout, TheGoalYawIsTwoEntriesLastThatTheMirrorFlipsInSineAndTheTurnKeeps) {
  ObservationConfig oc = testing::paper_config().observation;
  oc.waypoint_distance = true;
  oc.goal_yaw = true;
  const ObsLayout l = ObsLayout::from_config(oc);
  const int g = 19 + 14 * 21 + 1;
  EXPECT_EQ(l.goal_yaw_index(), g) << "after d_wp";
  EXPECT_EQ(l.dim(), g + 2);
  EXPECT_EQ(l.names()[g], "goal_yaw.cos2");
  EXPECT_EQ(l.names().back(), "goal_yaw.sin2");
  // Mirrored, dpsi -> -dpsi: the cosine stays and the sine flips; turned, dpsi -> dpsi - pi: both stay.
  const SignedPermutation mirror = mirror_observation_map(l), turn = turn_observation_map(l);
  for (int k : {g, g + 1}) {
    EXPECT_EQ(mirror.index[k], k);
    EXPECT_EQ(turn.index[k], k);
    EXPECT_EQ(turn.sign[k], 1.0f);
  }
  EXPECT_EQ(mirror.sign[g], 1.0f);
  EXPECT_EQ(mirror.sign[g + 1], -1.0f);
  for (const AgentSlice& a : mappo_agent_slices(l)) {
    ASSERT_EQ(a.obs_indices.size(), 9u + 154u + 3u);
    EXPECT_EQ(a.obs_indices[a.obs_indices.size() - 2], g);
    EXPECT_EQ(a.obs_indices.back(), g + 1);
  }
  oc.waypoint_distance = false;
  EXPECT_EQ(ObsLayout::from_config(oc).goal_yaw_index(), 19 + 14 * 21) << "right after z without d_wp";
}

TEST(MotionMap, IsTheDifferenceAndItsNoiseIsTwoMapsWorth) {
  const float now[3] = {1.0f, 0.0f, 1.0f}, past[3] = {0.0f, 1.0f, 1.0f};
  float dz[3];
  motion_map(3, now, past, dz);
  EXPECT_FLOAT_EQ(dz[0], 1.0f);   // a box arrived
  EXPECT_FLOAT_EQ(dz[1], -1.0f);  // a box left
  EXPECT_FLOAT_EQ(dz[2], 0.0f);   // a static box cancels
  ObservationConfig oc = testing::paper_config().observation;
  oc.motion = true;
  oc.height_outlier_prob = 0.0;
  const ObsLayout l = ObsLayout::from_config(oc);
  std::vector<float> z(static_cast<std::size_t>(l.height_points()), 0.0f);
  std::mt19937 rng(3);
  double sq = 0.0;
  const int reps = 200;
  for (int r = 0; r < reps; ++r) {
    std::fill(z.begin(), z.end(), 0.0f);
    augment_motion_map(l, oc, 1.0, rng, z.data());
    for (float v : z) sq += static_cast<double>(v) * v;
  }
  const double std_dz = std::sqrt(sq / (reps * l.height_points()));
  EXPECT_NEAR(std_dz, std::sqrt(2.0) * oc.noise_height, 0.05 * std::sqrt(2.0) * oc.noise_height);
}

}  // namespace
}  // namespace tandem
