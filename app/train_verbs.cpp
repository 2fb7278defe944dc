#include "train_verbs.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "config/config.h"
#include "core/text.h"
#include "rl/distributed.h"
#include "train/trainer.h"

namespace tandem::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::atomic<bool> g_stop{false};
void on_sigint(int) { g_stop.store(true); }

std::string git_commit() {
  std::string out;
  if (FILE* p = popen("git rev-parse --short HEAD 2>/dev/null", "r")) {
    char buf[64] = {0};
    if (fgets(buf, sizeof(buf), p)) out = buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

struct TrainFlags {
  std::string out;
  bool resume = false, force = false, distributed = false, init_widen = false;
  int iterations = 0;
  std::string method = "ppo", task = "carry", init, teacher, teacher_moving;
};

int run_train(const std::string& config_path, const TrainFlags& f, const std::string& command) {
  const Config cfg = load_cli_config(config_path);
  std::signal(SIGINT, on_sigint);
  TrainOptions opt;
  opt.out_dir = f.out;
  opt.resume = f.resume;
  opt.force = f.force;
  opt.max_iterations = f.iterations;
  opt.method = f.method;
  opt.task = f.task;
  opt.init_from = f.init;
  opt.init_widen = f.init_widen;
  if (f.init_widen && f.init.empty()) throw UserError("--init-widen needs --init CHECKPOINT");
  opt.teacher = f.teacher;
  opt.teacher_moving = f.teacher_moving;
  opt.stop = &g_stop;
  if (f.distributed) opt.distributed = distributed_options_from_env(cfg.train.distributed_timeout_s);
  const bool lead = !opt.distributed || opt.distributed->rank == 0;  // only rank 0 writes the run directory
  const json meta = {{"command", command}, {"commit", git_commit()}, {"config", config_path},
                     {"resume", f.resume}, {"method", f.method},     {"task", f.task},
                     {"init", f.init},     {"teacher", f.teacher},   {"teacher_moving", f.teacher_moving}};
  // Written by train_policy once every check has passed: a refused run leaves --out as it was.
  opt.start_files.emplace_back(f.resume ? "meta_resume.json" : "meta.json", json_text(meta, 2) + "\n");
  std::vector<TrainLogRow> rows;
  try {
    rows = train_policy(cfg, opt);
  } catch (const DistributedError& e) {
    std::fprintf(stderr, "tandem: error: distributed training stopped: %s\n", e.what());
    return 3;
  }
  if (!rows.empty() && lead) {
    const TrainLogRow& last = rows.back();
    char success[16] = "--";  // no episode ended in the last iteration
    if (last.episodes > 0) std::snprintf(success, sizeof success, "%.2f", last.success_rate);
    std::printf("done: %d iterations, success %s, level %.2f, %.1f min\n", last.iteration, success, last.mean_level,
                last.elapsed_s / 60.0);
  }
  return 0;
}

}  // namespace

void add_train_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs) {
  auto* train = app.add_subcommand("train", "train the high-level policy with PPO (or MAPPO) on the curriculum");
  auto f = std::make_shared<TrainFlags>();
  train->add_option("--out", f->out, "run directory, e.g. runs/NAME")->required();
  train->add_flag("--resume", f->resume, "continue from the run's latest checkpoint");
  train->add_flag("--force", f->force, "replace the run already in --out (its log and checkpoints are removed)");
  train
      ->add_option("--iterations", f->iterations,
                   "iterations to run (not given, shown as 0: the config's train.max_iterations, 2000 in "
                   "configs/paper.yaml and ours.yaml). The shipped models/ppo_centralized.pt is iteration 800 of "
                   "configs/ours.yaml: --iterations 800, 78 min on the project's 2-core machine shared with up to "
                   "three other runs and builds (docs/training.md)")
      ->check(in_range(1, 1000000));
  train->add_option("--method", f->method, "ppo (centralized policy) or mappo (decentralized baseline)")
      ->check(CLI::IsMember({"ppo", "mappo"}));
  train->add_option("--task", f->task, "carry (the high-level policy) or locomotion (the full-body robot's low level)")
      ->check(CLI::IsMember({"carry", "locomotion"}));
  train->add_flag("--distributed", f->distributed,
                  "one rank of a data-parallel run: RANK, WORLD_SIZE, MASTER_ADDR, MASTER_PORT from the "
                  "environment (tandem launch sets them)");
  train->add_option("--init", f->init, "start from this checkpoint (fine-tuning; iterations count from 0)")
      ->transform(input_file());
  train->add_flag("--init-widen", f->init_widen,
                  "--init's checkpoint observed a prefix of this observation (without d_wp, or without the motion "
                  "channel; --task locomotion: no height scan): widen it (new inputs at zero weight, same actions)");
  train
      ->add_option("--teacher", f->teacher,
                   "distil: this centralized checkpoint labels the transitions of the student (--method ppo or mappo; "
                   "needs ppo.distill_coef > 0; "
                   "configs/generality_distill.yaml)")
      ->transform(input_file());
  train
      ->add_option("--teacher-moving", f->teacher_moving,
                   "with --teacher: this checkpoint labels the transitions within train.teacher_moving_radius of a "
                   "moving box")
      ->transform(input_file());
  verbs.add(train, [&inv, f] { return run_train(inv.config, *f, inv.command); });
}

}  // namespace tandem::cli
