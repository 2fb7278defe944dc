#include "train/trainer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "env/memory_budget.h"
#include "support/test_config.h"

namespace fs = std::filesystem;

namespace tandem {
namespace {

// A tiny flat curriculum: 2 obstacle-free levels, short paths, few envs; an easy task for a short run.
Config tiny_config() {
  Config c = testing::small_config();
  c.terrain.N_C = 2;
  c.terrain.D_max = 0.0;
  c.terrain.rows = 1;
  c.paths.n_p = 150;
  c.paths.N_P = 60;
  c.paths.l_min = 2.0;
  c.paths.l_max = 4.0;
  c.curriculum.init_max_level = 0;
  c.terminations.episode_length_s = 12.0;
  c.num_envs = 32;
  c.num_threads = 2;
  c.ppo.num_steps_per_env = 24;
  c.train.save_interval = 5;
  c.source = "";
  return c;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tandem_trainer_test_" + name);
  fs::remove_all(d);
  return d;
}

TEST(Trainer, LayoutIdNamesTheObservation) {
  EXPECT_EQ(carry_layout_id(testing::paper_config()), "carry-v1:obs313:hmap14x21@0.3:act6");
  EXPECT_EQ(carry_layout_id(testing::paper_config(), "mappo"), "carry-v1:obs313:hmap14x21@0.3:act6:mappo");
  Config c = testing::paper_config();
  c.observation.motion = true;
  c.observation.waypoint_distance = true;
  EXPECT_EQ(carry_layout_id(c), "carry-v1:obs608:hmap14x21@0.3:dz1:dwp2:act6");
  c.observation.goal_yaw = true;
  EXPECT_EQ(carry_layout_id(c), "carry-v1:obs610:hmap14x21@0.3:dz1:dwp2:gyaw:act6");
  // Its prefixes drop the goal yaw, then d_wp, then the motion channel: each a shorter start of the observation.
  const std::vector<Config> prefixes = observation_prefixes(c);
  ASSERT_EQ(prefixes.size(), 3u);
  EXPECT_EQ(carry_layout_id(prefixes[0]), "carry-v1:obs608:hmap14x21@0.3:dz1:dwp2:act6");
  EXPECT_EQ(carry_layout_id(prefixes[1]), "carry-v1:obs607:hmap14x21@0.3:dz1:act6");
  EXPECT_EQ(carry_layout_id(prefixes[2]), "carry-v1:obs313:hmap14x21@0.3:act6");
}

TEST(Trainer, ACarryPolicyWidensToTheWaypointDistanceFromEitherPrefix) {
  Config c = tiny_config();
  c.num_envs = 4;
  c.ppo.num_steps_per_env = 4;
  const fs::path narrow_dir = fresh_dir("carry_narrow"), wide_dir = fresh_dir("carry_dwp");
  TrainOptions opt;
  opt.out_dir = narrow_dir.string();
  opt.max_iterations = 1;
  opt.quiet = true;
  train_policy(c, opt);  // neither the motion channel nor d_wp
  opt.out_dir = wide_dir.string();
  opt.init_from = (narrow_dir / "latest.pt").string();
  opt.init_widen = true;
  EXPECT_THROW(train_policy(c, opt), UserError) << "nothing to widen to";
  EXPECT_FALSE(fs::exists(wide_dir));
  c.observation.motion = true;
  c.observation.waypoint_distance = true;
  train_policy(c, opt);  // widened across both: the stored observation is the prefix without dz and d_wp
  EXPECT_TRUE(fs::exists(wide_dir / "latest.pt"));
  fs::remove_all(wide_dir);
  c.observation.waypoint_distance = false;
  opt.init_widen = false;
  opt.out_dir = wide_dir.string();
  opt.init_from = (narrow_dir / "latest.pt").string();
  EXPECT_THROW(train_policy(c, opt), UserError) << "without --init-widen the shorter checkpoint does not fit";
  fs::remove_all(narrow_dir);
  fs::remove_all(wide_dir);
}

TEST(Trainer, MethodsPickTheActorAndValueNormalization) {
  const Config cfg = testing::paper_config();
  ASSERT_FALSE(cfg.ppo.value_normalization);
  const PolicySpec ppo = carry_policy_spec(cfg, "ppo");
  EXPECT_TRUE(ppo.agents.empty());
  EXPECT_EQ(ppo.obs_dim, 313);
  EXPECT_FALSE(carry_ppo_config(cfg, "ppo").value_normalization);
  const PolicySpec mappo = carry_policy_spec(cfg, "mappo");
  ASSERT_EQ(mappo.agents.size(), 2u);
  EXPECT_EQ(mappo.agents[0].obs_indices.size(), 163u);
  EXPECT_EQ(mappo.layout_id, carry_layout_id(cfg, "mappo"));
  EXPECT_TRUE(carry_ppo_config(cfg, "mappo").value_normalization);
  EXPECT_THROW(carry_policy_spec(cfg, "ippo"), UserError);
  TrainOptions opt;
  opt.out_dir = fresh_dir("bad_method").string();
  opt.method = "ippo";
  opt.quiet = true;
  EXPECT_THROW(train_policy(tiny_config(), opt), UserError);
}

TEST(Trainer, LogsCheckpointsAndResumesTheSameCurve) {
  const Config cfg = tiny_config();
  const fs::path dir = fresh_dir("resume");
  TrainOptions opt;
  opt.out_dir = dir.string();
  opt.max_iterations = 6;
  opt.quiet = true;
  const auto rows = train_policy(cfg, opt);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows.back().iteration, 6);
  EXPECT_TRUE(fs::exists(dir / "latest.pt"));
  EXPECT_TRUE(fs::exists(dir / "model_5.pt"));
  EXPECT_TRUE(fs::exists(dir / "model_6.pt"));
  EXPECT_TRUE(fs::exists(dir / "curriculum_levels.txt"));
  opt.resume = true;
  opt.max_iterations = 8;
  const auto more = train_policy(cfg, opt);
  ASSERT_EQ(more.size(), 2u);
  EXPECT_EQ(more.front().iteration, 7) << "the iteration count continues";
  std::ifstream log(dir / "log.csv");
  std::string line;
  int lines = 0;
  while (std::getline(log, line)) ++lines;
  EXPECT_EQ(lines, 1 + 8) << "header plus one row per iteration, none repeated";
}

TEST(Trainer, ResumeWithoutACheckpointIsAUserError) {
  TrainOptions opt;
  opt.out_dir = fresh_dir("nothing").string();
  opt.resume = true;
  opt.quiet = true;
  EXPECT_THROW(train_policy(tiny_config(), opt), UserError);
}

TEST(Trainer, ARefusedRunWritesNothing) {
  // A new directory: an --init that does not load leaves no directory, no meta file.
  TrainOptions opt;
  opt.out_dir = fresh_dir("refused").string();
  opt.init_from = (fs::path(opt.out_dir).parent_path() / "tandem_no_such_checkpoint.pt").string();
  opt.quiet = true;
  opt.start_files = {{"meta.json", "{}\n"}};
  EXPECT_THROW(train_policy(tiny_config(), opt), UserError);
  EXPECT_FALSE(fs::exists(opt.out_dir));
  // An existing run: a second run is refused before its meta file replaces the run's.
  fs::create_directories(opt.out_dir);
  std::ofstream(fs::path(opt.out_dir) / "log.csv") << "iteration\n1\n";
  std::ofstream(fs::path(opt.out_dir) / "meta.json") << "old\n";
  opt.init_from.clear();
  try {
    train_policy(tiny_config(), opt);
    ADD_FAILURE() << "a second run into a run directory was accepted";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("already holds a run"), std::string::npos) << e.what();
  }
  std::ifstream meta(fs::path(opt.out_dir) / "meta.json");
  std::string text;
  std::getline(meta, text);
  EXPECT_EQ(text, "old");
  // An existing empty directory stays, empty, when the run is refused.
  fs::remove_all(opt.out_dir);
  fs::create_directories(opt.out_dir);
  opt.init_from = "/nonexistent/x.pt";
  EXPECT_THROW(train_policy(tiny_config(), opt), UserError);
  EXPECT_TRUE(fs::is_directory(opt.out_dir));
  EXPECT_TRUE(fs::is_empty(opt.out_dir));
  fs::remove_all(opt.out_dir);
}

TEST(Trainer, CheckRunDir) {
  TrainOptions opt;
  opt.out_dir = fresh_dir("check").string();
  EXPECT_NO_THROW(check_run_dir(opt));  // a new directory
  opt.resume = true;
  EXPECT_THROW(check_run_dir(opt), UserError);  // nothing to resume
  fs::create_directories(opt.out_dir);
  std::ofstream(fs::path(opt.out_dir) / "latest.pt") << "x";
  EXPECT_NO_THROW(check_run_dir(opt));
  opt.init_from = "a.pt";
  EXPECT_THROW(check_run_dir(opt), UserError);  // resume and init
  opt.init_from.clear();
  opt.resume = false;
  EXPECT_THROW(check_run_dir(opt), UserError);  // a run is there
  opt.force = true;
  EXPECT_NO_THROW(check_run_dir(opt));
  EXPECT_TRUE(fs::exists(fs::path(opt.out_dir) / "latest.pt"));  // checking removes nothing
  const fs::path file = fs::path(opt.out_dir) / "latest.pt";
  opt.out_dir = file.string();
  EXPECT_THROW(check_run_dir(opt), UserError);  // a file, not a directory
  fs::remove_all(file.parent_path());
}

TEST(Trainer, EnvsBeyondTheMemoryAreRefusedBeforeAnyIsBuilt) {
  if (available_memory_bytes() > (std::size_t{128} << 30)) GTEST_SKIP() << "65536 envs may fit this machine";
  Config c = tiny_config();
  c.num_envs = 65536;
  c.ppo.num_steps_per_env = 4;
  TrainOptions opt;
  opt.out_dir = fresh_dir("memory").string();
  opt.quiet = true;
  try {
    train_policy(c, opt);
    ADD_FAILURE() << "65536 envs were accepted";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("num_envs = 65536 envs needs about"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(opt.out_dir));
}

TEST(Trainer, StopFlagEndsTheRunWithACheckpoint) {
  std::atomic<bool> stop{true};
  TrainOptions opt;
  opt.out_dir = fresh_dir("stop").string();
  opt.max_iterations = 50;
  opt.stop = &stop;
  opt.quiet = true;
  const auto rows = train_policy(tiny_config(), opt);
  EXPECT_EQ(rows.size(), 1u);
  EXPECT_TRUE(fs::exists(fs::path(opt.out_dir) / "latest.pt"));
}

/// Episode-weighted mean of `field` over the rows of iterations from..to.
double window(const std::vector<TrainLogRow>& rows, int from, int to, double TrainLogRow::*field) {
  double s = 0.0;
  int n = 0;
  for (const TrainLogRow& r : rows)
    if (r.iteration >= from && r.iteration <= to) {
      s += r.*field * r.episodes;
      n += r.episodes;
    }
  return n ? s / n : 0.0;
}

TEST(Trainer, ATinyBudgetLearnsToReachShortGoals) {
  const Config cfg = tiny_config();
  TrainOptions opt;
  opt.out_dir = fresh_dir("learn").string();
  opt.max_iterations = 40;
  opt.quiet = true;
  const auto rows = train_policy(cfg, opt);
  const double early = window(rows, 1, 10, &TrainLogRow::success_rate);
  const double late = window(rows, 31, 40, &TrainLogRow::success_rate);
  EXPECT_GT(late, early + 0.3) << "success early " << early << ", late " << late;
  EXPECT_GT(window(rows, 31, 40, &TrainLogRow::mean_return), window(rows, 1, 10, &TrainLogRow::mean_return));
}

TEST(Trainer, ATinyMappoBudgetLearnsToReachShortGoalsAndResumes) {
  const Config cfg = tiny_config();
  TrainOptions opt;
  opt.out_dir = fresh_dir("learn_mappo").string();
  opt.method = "mappo";
  opt.max_iterations = 40;
  opt.quiet = true;
  const auto rows = train_policy(cfg, opt);
  const double early = window(rows, 1, 10, &TrainLogRow::success_rate);
  const double late = window(rows, 31, 40, &TrainLogRow::success_rate);
  EXPECT_GT(late, early + 0.3) << "success early " << early << ", late " << late;
  EXPECT_GT(window(rows, 31, 40, &TrainLogRow::mean_return), window(rows, 1, 10, &TrainLogRow::mean_return));
  // Its checkpoint is a MAPPO one: it resumes as mappo and is refused as ppo.
  opt.resume = true;
  opt.max_iterations = 41;
  EXPECT_EQ(train_policy(cfg, opt).size(), 1u);
  opt.method = "ppo";
  EXPECT_THROW(train_policy(cfg, opt), UserError);
}

TEST(Trainer, DistillationIsRefusedWithoutItsPartsBeforeAnythingIsWritten) {
  Config cfg = tiny_config();
  TrainOptions opt;
  opt.out_dir = fresh_dir("distill_refused").string();
  opt.quiet = true;
  const auto refused = [&](const Config& c, const std::string& words) {
    try {
      train_policy(c, opt);
      ADD_FAILURE() << "accepted; expected: " << words;
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(opt.out_dir));
  };
  cfg.ppo.distill_coef = 1.0;
  refused(cfg, "needs a teacher");
  cfg.ppo.distill_coef = 0.0;
  cfg.ppo.distill_only = true;
  refused(cfg, "distill_only needs ppo.distill_coef > 0");
  cfg.ppo.distill_only = false;
  opt.teacher = "/nonexistent/teacher.pt";
  refused(cfg, "needs ppo.distill_coef > 0");
  opt.teacher.clear();
  opt.teacher_moving = "/nonexistent/teacher.pt";
  refused(cfg, "--teacher-moving needs --teacher");
  cfg.ppo.distill_coef = 1.0;
  opt.teacher = opt.teacher_moving;
  opt.teacher_moving.clear();
  opt.task = "locomotion";
  refused(cfg, "distils into a carry policy only");
  opt.task = "carry";
  refused(cfg, "teacher '/nonexistent/teacher.pt'");
}

TEST(Trainer, ADistilledStudentLearnsItsTeachersActions) {
  const Config cfg = tiny_config();
  TrainOptions opt;
  opt.out_dir = fresh_dir("teacher").string();
  opt.max_iterations = 10;
  opt.quiet = true;
  train_policy(cfg, opt);
  Config student = cfg;
  student.seed = cfg.seed + 1;
  student.ppo.distill_coef = 1.0;
  student.ppo.distill_only = true;
  TrainOptions s;
  s.out_dir = fresh_dir("student").string();
  s.max_iterations = 12;
  s.quiet = true;
  s.teacher = (fs::path(opt.out_dir) / "latest.pt").string();
  const auto rows = train_policy(student, s);
  ASSERT_EQ(rows.size(), 12u);
  EXPECT_GT(rows.front().distill_loss, 0.0);
  EXPECT_LT(rows.back().distill_loss, 0.3 * rows.front().distill_loss);
  EXPECT_EQ(rows.back().moving_teacher_share, 0.0) << "no moving teacher given";
  // MAPPO's decentralized actor learns them too, each agent from its own half of the observation.
  TrainOptions d = s;
  d.out_dir = fresh_dir("student_mappo").string();
  d.method = "mappo";
  const auto mappo_rows = train_policy(student, d);
  ASSERT_EQ(mappo_rows.size(), 12u);
  EXPECT_LT(mappo_rows.back().distill_loss, 0.5 * mappo_rows.front().distill_loss);
  // A MAPPO checkpoint is no teacher: refused before the run directory is touched.
  TrainOptions m = opt;
  m.out_dir = fresh_dir("teacher_mappo").string();
  m.method = "mappo";
  m.max_iterations = 1;
  train_policy(cfg, m);
  s.out_dir = fresh_dir("student_of_mappo").string();
  s.teacher = (fs::path(m.out_dir) / "latest.pt").string();
  EXPECT_THROW(train_policy(student, s), UserError);
  EXPECT_FALSE(fs::exists(s.out_dir));
}

}  // namespace
}  // namespace tandem

#include "env/locomotion_env.h"
#include "sim/locomotion.h"

namespace tandem {
namespace {

TEST(Trainer, LocomotionTaskWritesAFrozenPolicyTheFullBodyModelLoads) {
  Config c = testing::paper_config();
  c.locomotion_task.num_envs = 8;
  c.locomotion_task.ppo.num_steps_per_env = 8;
  c.locomotion_task.save_interval = 2;
  c.num_threads = 1;
  c.source = "";
  const fs::path dir = fresh_dir("locomotion");
  TrainOptions opt;
  opt.out_dir = dir.string();
  opt.task = "locomotion";
  opt.max_iterations = 2;
  opt.quiet = true;
  const auto rows = train_policy(c, opt);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows.back().term_means.size(), locomotion_term_names().size());
  EXPECT_TRUE(fs::exists(dir / "model_2.pt"));
  const auto frozen = load_locomotion_policy((dir / "latest.mlp").string(), c.quadruped.height_scan);
  EXPECT_EQ(frozen->obs_dim(), LocomotionLayout::kObsDim);
  EXPECT_EQ(frozen->action_dim(), LocomotionLayout::kActionDim);
  // The frozen actor acts as the checkpoint's deterministic actor.
  Ppo ppo(c.locomotion_task.ppo, locomotion_policy_spec(c.quadruped.height_scan), 1, 1);
  ppo.load((dir / "latest.pt").string());
  std::vector<float> obs(LocomotionLayout::kObsDim);
  for (int k = 0; k < LocomotionLayout::kObsDim; ++k) obs[k] = 0.1f * static_cast<float>(k % 7) - 0.3f;
  std::vector<float> a(LocomotionLayout::kActionDim), b(LocomotionLayout::kActionDim);
  ppo.act_deterministic(obs.data(), a.data(), 1);
  frozen->act(obs.data(), b.data());
  for (int k = 0; k < LocomotionLayout::kActionDim; ++k) EXPECT_NEAR(a[k], b[k], 1e-5) << k;
  opt.method = "mappo";
  EXPECT_THROW(train_policy(c, opt), UserError);
  opt.method = "ppo";
  opt.task = "dance";
  EXPECT_THROW(train_policy(c, opt), UserError);
  fs::remove_all(dir);
}

TEST(Trainer, ABlindLocomotionPolicyWidensToTheHeightScan) {
  Config c = testing::paper_config();
  c.locomotion_task.num_envs = 4;
  c.locomotion_task.ppo.num_steps_per_env = 4;
  c.num_threads = 1;
  c.source = "";
  const fs::path blind_dir = fresh_dir("locomotion_blind"), scan_dir = fresh_dir("locomotion_scan");
  TrainOptions opt;
  opt.out_dir = blind_dir.string();
  opt.task = "locomotion";
  opt.max_iterations = 1;
  opt.quiet = true;
  train_policy(c, opt);
  // Widening needs the scan on; then the run starts from the blind policy with 45 more inputs.
  opt.out_dir = scan_dir.string();
  opt.init_from = (blind_dir / "latest.pt").string();
  opt.init_widen = true;
  EXPECT_THROW(train_policy(c, opt), UserError);
  EXPECT_FALSE(fs::exists(scan_dir));
  c.quadruped.height_scan.enabled = true;
  train_policy(c, opt);
  const auto frozen = load_locomotion_policy((scan_dir / "latest.mlp").string(), c.quadruped.height_scan);
  EXPECT_EQ(frozen->obs_dim(), LocomotionLayout::obs_dim(c.quadruped.height_scan));
  // Without --init-widen the blind checkpoint does not fit the seeing policy.
  fs::remove_all(scan_dir);
  opt.init_widen = false;
  EXPECT_THROW(train_policy(c, opt), UserError);
  fs::remove_all(blind_dir);
  fs::remove_all(scan_dir);
}

}  // namespace
}  // namespace tandem
