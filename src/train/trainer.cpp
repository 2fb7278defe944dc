#include "train/trainer.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include <unistd.h>

#include "core/error.h"
#include "core/io.h"
#include "core/process.h"
#include "env/observation.h"
#include "env/locomotion_env.h"
#include "env/memory_budget.h"
#include "env/vec_env.h"
#include "rl/ppo.h"
#include "train/run_identity.h"
#include "train/teachers.h"

namespace fs = std::filesystem;

namespace tandem {

namespace {

constexpr const char* kLatest = "latest.pt";
constexpr const char* kLevels = "curriculum_levels.txt";
constexpr const char* kLog = "log.csv";

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string eta_text(double s) {
  const int t = static_cast<int>(s + 0.5);
  return t >= 3600 ? fmt::format("{}h{:02}m", t / 3600, t / 60 % 60) : fmt::format("{}m{:02}s", t / 60, t % 60);
}

void write_atomically(const fs::path& path, const std::string& text) { write_file_atomic(path.string(), text); }

std::string csv_row(const TrainLogRow& r) {
  std::string s = fmt::format("{},{:.6g},{:.4g},{:.4g},{:.4g},{}", r.iteration, r.mean_return, r.mean_episode_length_s,
                              r.success_rate, r.mean_level, r.episodes);
  for (double t : r.term_means) s += fmt::format(",{:.6g}", t);
  s += fmt::format(
      ",{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.1f},{:.3f},{:.3f},{:.1f},{:.1f},{:.1f},{},{},{:.6g},{:.4g}\n",
      r.value_loss, r.surrogate_loss, r.entropy, r.kl, r.learning_rate, r.mean_std, r.env_steps_per_s, r.collect_s,
      r.update_s, r.elapsed_s, r.eta_s, r.peak_rss_mib, r.invalid_action_resets, r.diverged_resets, r.distill_loss,
      r.moving_teacher_share);
  return s;
}

// Keeps the log rows up to the checkpoint's iteration (a resumed run rewrites what came after it).
std::string kept_log(const fs::path& path, int checkpoint_iteration) {
  std::istringstream in(path_kind(path.string(), "--resume") == PathKind::kMissing
                            ? std::string()
                            : read_user_file(path.string(), kLogFile));
  std::string line, out;
  if (!std::getline(in, line)) return "";
  out = line + "\n";
  while (std::getline(in, line)) {
    const int it = std::atoi(line.c_str());
    if (it <= checkpoint_iteration) out += line + "\n";
  }
  return out;
}

void check_method(const std::string& method) {
  if (method != "ppo" && method != "mappo")
    throw UserError(fmt::format("training method '{}' is not ppo or mappo", method));
}

}  // namespace

std::string carry_layout_id(const Config& cfg, const std::string& method) {
  check_method(method);
  const ObsLayout l = ObsLayout::from_config(cfg.observation);
  return fmt::format("carry-v1:obs{}:hmap{}x{}@{}{}{}{}:act{}{}", l.dim(), l.nx, l.ny, l.h_res,
                     l.motion ? fmt::format(":dz{}", cfg.observation.motion_delay_s) : "",
                     l.waypoint_distance ? fmt::format(":dwp{}", cfg.observation.waypoint_distance_max) : "",
                     l.goal_yaw ? ":gyaw" : "", ObsLayout::kActionDim, method == "mappo" ? ":mappo" : "");
}

std::vector<Config> observation_prefixes(const Config& cfg) {
  // The goal yaw is last, d_wp before it and the motion channel before that, so dropping them in that order keeps a
  // prefix.
  std::vector<Config> prefixes;
  Config c = cfg;
  if (c.observation.goal_yaw) {
    c.observation.goal_yaw = false;
    prefixes.push_back(c);
  }
  if (c.observation.waypoint_distance) {
    c.observation.waypoint_distance = false;
    prefixes.push_back(c);
  }
  if (c.observation.motion) {
    c.observation.motion = false;
    prefixes.push_back(c);
  }
  return prefixes;
}

std::optional<LoadedCarryPolicy> load_as_first_layout(const std::vector<Config>& layouts, const std::string& method,
                                                      const std::string& path, std::string& reasons) {
  for (const Config& c : layouts) {
    LoadedCarryPolicy p{carry_policy_spec(c, method), nullptr};
    p.policy = std::make_unique<Ppo>(carry_ppo_config(c, method), p.spec, 1, c.seed);
    try {
      p.policy->load(path);
    } catch (const UserError& e) {
      reasons += fmt::format("\n  as {}: {}", p.spec.layout_id, e.what());
      continue;
    }
    return p;
  }
  return std::nullopt;
}

PolicySpec carry_policy_spec(const Config& cfg, const std::string& method) {
  const ObsLayout layout = ObsLayout::from_config(cfg.observation);
  PolicySpec spec;
  spec.obs_dim = layout.dim();
  spec.action_dim = ObsLayout::kActionDim;
  spec.action_low.assign(spec.action_dim, static_cast<float>(cfg.action.v_min));
  spec.action_high.assign(spec.action_dim, static_cast<float>(cfg.action.v_max));
  spec.layout_id = carry_layout_id(cfg, method);
  if (method == "mappo") spec.agents = mappo_agent_slices(layout);
  // The reflection maps y and yaw rates to their negatives: it is a symmetry only of a symmetric action range.
  if (cfg.action.v_min == -cfg.action.v_max) {
    spec.obs_mirror = mirror_observation_map(layout);
    spec.action_mirror = mirror_action_map();
  }
  return spec;
}

PpoConfig carry_ppo_config(const Config& cfg, const std::string& method) {
  check_method(method);
  PpoConfig c = cfg.ppo;
  if (method == "mappo") c.value_normalization = true;
  return c;
}

std::vector<std::string> train_log_columns(const std::vector<std::string>& term_names) {
  std::vector<std::string> c(kTrainLogHeadColumns.begin(), kTrainLogHeadColumns.end());
  for (const std::string& t : term_names) c.push_back("term_" + t);
  c.insert(c.end(), kTrainLogTailColumns.begin(), kTrainLogTailColumns.end());
  return c;
}

namespace {

/// One finished episode as the training log sees it, whatever the task.
struct TaskEpisode {
  double episode_return = 0.0, length_s = 0.0;
  bool success = false;
  std::vector<double> term_sums;
};

/// What the training loop needs of a task: a vectorized env, its policy spec and learner, and what a
/// checkpoint keeps beside the policy.
class TrainTask {
 public:
  virtual ~TrainTask() = default;
  virtual int num_envs() const = 0;
  virtual int num_threads() const = 0;
  virtual void reset() = 0;
  virtual void step(const float* actions) = 0;
  virtual const float* observations() const = 0;
  virtual const float* rewards() const = 0;
  virtual const std::uint8_t* dones() const = 0;
  virtual const std::uint8_t* time_outs() const = 0;
  virtual std::vector<TaskEpisode> drain() = 0;
  virtual double mean_level() const = 0;
  virtual int invalid_action_resets() const = 0;
  virtual int diverged_resets() const = 0;
  virtual std::vector<std::string> term_names() const = 0;
  /// The envs' curriculum levels (empty: the task has none).
  virtual std::vector<double> levels() const = 0;
  /// Writes what a checkpoint keeps beside the policy: `all_levels` (every rank's envs, rank order), the frozen
  /// actor.
  virtual void save_extra(const fs::path& out, const Ppo& ppo, int iteration,
                          const std::vector<double>& all_levels) const = 0;
  /// Restores the levels of this rank's envs: entries first.. of a saved levels file's text.
  virtual void load_extra(const std::string& levels_text, std::size_t first) = 0;
  /// Each env's distance from its object to the nearest moving box [m] (infinity: none, or a task without them).
  virtual std::vector<double> moving_box_distances() const {
    return std::vector<double>(num_envs(), std::numeric_limits<double>::infinity());
  }
  /// Each env's distance from its system to the nearest obstacle, min of d_min over its bodies [m] (infinity: none).
  virtual std::vector<double> obstacle_distances() const {
    return std::vector<double>(num_envs(), std::numeric_limits<double>::infinity());
  }
  /// Each env's distance from its object to its episode's last waypoint [m] (infinity: a task without goals).
  virtual std::vector<double> goal_distances() const {
    return std::vector<double>(num_envs(), std::numeric_limits<double>::infinity());
  }
  /// Each env's observation.goal_yaw weight a (0: no yaw asked for, or a task without it).
  virtual std::vector<double> goal_yaw_weights() const { return std::vector<double>(num_envs(), 0.0); }
};

/// The TrainTask verbs every batched env answers the same way.
template <class V>
class BatchedTask : public TrainTask {
 public:
  int num_envs() const override { return venv_.num_envs(); }
  int num_threads() const override { return venv_.num_threads(); }
  void reset() override { venv_.reset(); }
  void step(const float* a) override { venv_.step(a); }
  const float* observations() const override { return venv_.observations(); }
  const float* rewards() const override { return venv_.rewards(); }
  const std::uint8_t* dones() const override { return venv_.dones(); }
  const std::uint8_t* time_outs() const override { return venv_.time_outs(); }
  int diverged_resets() const override { return venv_.diverged_resets(); }

 protected:
  template <class... Args>
  explicit BatchedTask(Args&&... args) : venv_(std::forward<Args>(args)...) {}
  /// Each env's curriculum level, in env order.
  std::vector<double> env_levels() const {
    std::vector<double> v;
    for (int i = 0; i < venv_.num_envs(); ++i) v.push_back(venv_.env(i).level());
    return v;
  }
  /// Writes every rank's levels to the run's levels file, one a line.
  static void write_levels(const fs::path& out, const std::vector<double>& all_levels) {
    std::string levels;
    for (double l : all_levels) levels += fmt::format("{}\n", static_cast<int>(l));
    write_atomically(out / kLevels, levels);
  }
  /// Sets this rank's envs' levels from entries first.. of a levels file's text, those `valid` accepts.
  template <class Valid>
  void read_levels(const std::string& levels_text, std::size_t first, Valid valid) {
    std::istringstream lv(levels_text);
    int l = 0;
    for (std::size_t k = 0; k < first && (lv >> l); ++k) {}
    for (int i = 0; i < venv_.num_envs() && (lv >> l); ++i)
      if (valid(l)) venv_.env(i).set_level(l);
  }
  V venv_;
};

/// The carrying task on the curriculum (PPO or MAPPO).
class CarryTask final : public BatchedTask<VecEnv> {
 public:
  CarryTask(const Config& cfg, std::shared_ptr<const CurriculumSource> source)
      : BatchedTask(cfg, source, cfg.num_envs, cfg.num_threads),
        source_(std::move(source)),
        hl_dt_(1.0 / cfg.sim.hl_rate_hz) {}
  std::vector<TaskEpisode> drain() override {
    std::vector<TaskEpisode> out;
    for (const EpisodeLog& e : venv_.drain_episode_logs())
      out.push_back({e.episode_return, e.steps * hl_dt_, e.success, e.term_sums});
    return out;
  }
  double mean_level() const override { return venv_.mean_level(); }
  int invalid_action_resets() const override { return venv_.invalid_action_resets(); }
  std::vector<double> moving_box_distances() const override {
    std::vector<double> d(num_envs());
    for (int i = 0; i < num_envs(); ++i) d[i] = venv_.env(i).moving_box_distance();
    return d;
  }
  std::vector<double> goal_distances() const override {
    std::vector<double> d(num_envs());
    for (int i = 0; i < num_envs(); ++i) d[i] = venv_.env(i).goal_distance();
    return d;
  }
  std::vector<double> goal_yaw_weights() const override {
    std::vector<double> a(num_envs());
    for (int i = 0; i < num_envs(); ++i) a[i] = venv_.env(i).goal_yaw_weight();
    return a;
  }
  std::vector<double> obstacle_distances() const override {
    std::vector<double> d(num_envs());
    for (int i = 0; i < num_envs(); ++i) {
      const std::array<double, 3>& d_min = venv_.env(i).d_min();
      d[i] = *std::min_element(d_min.begin(), d_min.end());
    }
    return d;
  }
  std::vector<std::string> term_names() const override {
    std::vector<std::string> n;
    for (const RewardTerm& t : venv_.env(0).reward_terms()) n.push_back(t.name);
    return n;
  }
  std::vector<double> levels() const override { return env_levels(); }
  void save_extra(const fs::path& out, const Ppo&, int, const std::vector<double>& all_levels) const override {
    write_levels(out, all_levels);
  }
  void load_extra(const std::string& levels_text, std::size_t first) override {
    read_levels(levels_text, first, [this](int l) { return l >= 0 && l < source_->num_levels(); });
  }

 private:
  std::shared_ptr<const CurriculumSource> source_;
  double hl_dt_;
};

/// The locomotion task; "success" is an episode that ends without a fall.
class LocomotionTask final : public BatchedTask<LocomotionVecEnv> {
 public:
  explicit LocomotionTask(const Config& cfg) : BatchedTask(cfg, cfg.locomotion_task.num_envs, cfg.num_threads) {}
  std::vector<TaskEpisode> drain() override {
    std::vector<TaskEpisode> out;
    for (const LocomotionEpisode& e : venv_.drain_episode_logs())
      out.push_back({e.episode_return, e.length_s, !e.fell, e.term_sums});
    return out;
  }
  /// The mean relief curriculum level (0 on flat ground).
  double mean_level() const override {
    double s = 0.0;
    for (int i = 0; i < venv_.num_envs(); ++i) s += venv_.env(i).level();
    return s / venv_.num_envs();
  }
  int invalid_action_resets() const override { return 0; }
  std::vector<std::string> term_names() const override { return locomotion_term_names(); }
  std::vector<double> levels() const override { return env_levels(); }
  void save_extra(const fs::path& out, const Ppo& ppo, int iteration,
                  const std::vector<double>& all_levels) const override {
    const MlpPolicy frozen = ppo.export_actor();
    frozen.save((out / fmt::format("model_{}.mlp", iteration)).string());
    frozen.save((out / "latest.mlp").string());
    write_levels(out, all_levels);
  }
  void load_extra(const std::string& levels_text, std::size_t first) override {
    read_levels(levels_text, first, [](int l) { return l >= 0; });  // set_level clamps to the last level
  }
};

}  // namespace

PolicySpec locomotion_policy_spec(const HeightScanConfig& scan) {
  PolicySpec spec;
  spec.obs_dim = LocomotionLayout::obs_dim(scan);
  spec.action_dim = LocomotionLayout::kActionDim;
  spec.action_low.assign(spec.action_dim, -1.0f);
  spec.action_high.assign(spec.action_dim, 1.0f);
  spec.layout_id = LocomotionLayout::id(scan);
  return spec;
}

namespace {

/// How long a run trains and how often it writes a checkpoint.
struct RunLength {
  int max_iterations = 0, save_interval = 0;
};

/// The run length of `opt`'s task; a task or method that train_policy cannot train is a UserError.
RunLength run_length(const Config& cfg, const TrainOptions& opt) {
  const bool locomotion = opt.task == "locomotion";
  if (!locomotion && opt.task != "carry")
    throw UserError(fmt::format("training task '{}' is not carry or locomotion", opt.task));
  if (locomotion && opt.method != "ppo") throw UserError("--task locomotion trains with --method ppo only");
  check_method(opt.method);
  RunLength len;
  len.max_iterations = opt.max_iterations > 0 ? opt.max_iterations
                       : locomotion           ? cfg.locomotion_task.max_iterations
                                              : cfg.train.max_iterations;
  len.save_interval = locomotion ? cfg.locomotion_task.save_interval : cfg.train.save_interval;
  return len;
}

/// Refuses (UserError) a distillation that cannot run: teachers outside the carry task (the student is centralized
/// or MAPPO's decentralized actor; the teachers are centralized) or distributed,
/// a moving teacher without the default one, and a distill_coef that has no teacher or a teacher no distill_coef.
void check_distillation(const Config& cfg, const TrainOptions& opt) {
  const PpoConfig& pc = opt.task == "locomotion" ? cfg.locomotion_task.ppo : cfg.ppo;
  const std::string key = opt.task == "locomotion" ? "locomotion_task.ppo" : "ppo";
  if (!opt.teacher_moving.empty() && opt.teacher.empty())
    throw UserError("--teacher-moving needs --teacher (the teacher of every other transition)");
  if (pc.distill_only && pc.distill_coef <= 0.0)
    throw UserError(fmt::format("{}.distill_only needs {}.distill_coef > 0, got {}", key, key, pc.distill_coef));
  if (opt.teacher.empty()) {
    if (pc.distill_coef > 0.0)
      throw UserError(fmt::format("{}.distill_coef = {} needs a teacher: pass --teacher CKPT (or set it to 0)", key,
                                  pc.distill_coef));
    return;
  }
  if (opt.task != "carry")
    throw UserError("--teacher distils into a carry policy only (--task carry), not " + opt.task);
  if (opt.distributed) throw UserError("--teacher runs alone, not distributed");
  if (pc.distill_coef <= 0.0)
    throw UserError(
        fmt::format("--teacher needs ppo.distill_coef > 0 (the weight of its term), got {}", pc.distill_coef));
}

/// The run files already in `out` (log, checkpoints, config copy, curriculum state); none when it is no directory.
std::vector<fs::path> run_files_in(const fs::path& out) {
  std::vector<fs::path> run_files;
  std::error_code ec;
  if (!fs::is_directory(out, ec)) return run_files;
  for (auto it = fs::directory_iterator(out, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const fs::path& p = it->path();
    const std::string name = p.filename().string();
    if (name == kLog || name == "config.yaml" || name == kLevels ||
        (name.rfind("model_", 0) == 0 && (p.extension() == ".pt" || p.extension() == ".mlp")) || name == kLatest ||
        name == "latest.mlp")
      run_files.push_back(p);
  }
  if (ec) throw UserError(fmt::format("cannot list {}: {}", out.string(), ec.message()));
  return run_files;
}

/// Creates `out` (after check_run_dir passed): removes the run files a --force replaces, then creates the
/// directory. Returns the directories it created, outermost first (removed again when the run fails to start).
std::vector<fs::path> make_run_dir(const fs::path& out, const TrainOptions& opt) {
  if (opt.force && !opt.resume)
    for (const fs::path& f : run_files_in(out)) {
      std::error_code ec;
      fs::remove(f, ec);
      if (ec) throw UserError(fmt::format("--force: cannot remove {}: {}", f.string(), ec.message()));
    }
  std::vector<fs::path> created;
  std::error_code ec;
  for (fs::path p = fs::absolute(out, ec); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created.insert(created.begin(), p);
    if (p == p.parent_path()) break;
  }
  fs::create_directories(out, ec);
  if (ec) throw UserError(fmt::format("cannot create {}: {}", out.string(), ec.message()));
  return created;
}

/// Undoes the start of a run that fails before its first iteration: removes the files it wrote (never those it
/// found) and the directories it created.
class RunStart {
 public:
  RunStart(fs::path out, std::vector<fs::path> created_dirs) : out_(std::move(out)), dirs_(std::move(created_dirs)) {}
  RunStart(const RunStart&) = delete;
  RunStart& operator=(const RunStart&) = delete;
  ~RunStart() {
    if (done_) return;
    std::error_code ec;
    for (const fs::path& f : files_) fs::remove(f, ec);
    for (auto it = dirs_.rbegin(); it != dirs_.rend(); ++it) fs::remove(*it, ec);  // only when empty
  }
  /// `name` inside the run directory, removed on failure unless it was there before.
  fs::path file(const std::string& name) {
    const fs::path p = out_ / name;
    std::error_code ec;
    if (!fs::exists(p, ec)) files_.push_back(p);
    return p;
  }
  void done() { done_ = true; }

 private:
  fs::path out_;
  std::vector<fs::path> dirs_, files_;
  bool done_ = false;
};

}  // namespace

void check_run_dir(const TrainOptions& opt) {
  const fs::path out(opt.out_dir);
  if (opt.resume && !opt.init_from.empty()) throw UserError("--resume and --init exclude each other");
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec))
    throw UserError(fmt::format("--out {} is not a directory", out.string()));
  if (opt.resume) {
    if (!fs::is_regular_file(out / kLatest, ec))
      throw UserError(fmt::format("--resume: no checkpoint {} to resume from", (out / kLatest).string()));
    return;
  }
  const std::vector<fs::path> run_files = run_files_in(out);
  if (!run_files.empty() && !opt.force)
    throw UserError(
        fmt::format("{} already holds a run ({} files, e.g. {}): pass --resume to continue it or --force "
                    "to replace it",
                    out.string(), run_files.size(), run_files.front().filename().string()));
}

namespace {

/// A task to train, with the policy it trains and the learner's hyper-parameters.
struct TaskSetup {
  std::unique_ptr<TrainTask> task;
  PolicySpec spec;
  PpoConfig pc;
};

/// The task of `rank`, whose envs seed rank_env_seed(...) + env_id; the curriculum's paths are every rank's.
/// Its envs and rollout buffer are checked against the memory available before any is built.
TaskSetup make_task(const Config& cfg, const TrainOptions& opt, int rank) {
  TaskSetup t;
  Config env_cfg = cfg;
  const auto fits = [&](std::size_t env_bytes, int envs, const std::string& key) {
    const std::size_t rollout = rollout_buffer_bytes(envs, t.pc.num_steps_per_env, t.spec.obs_dim, t.spec.action_dim);
    require_memory(env_bytes + rollout, fmt::format("{} = {} envs", key, envs),
                   fmt::format("{:.0f} KiB per env, {:.1f} MiB of rollout buffer for {} steps",
                               env_bytes / 1024.0 / envs, rollout / 1048576.0, t.pc.num_steps_per_env));
  };
  if (opt.task == "locomotion") {
    env_cfg.seed = rank_env_seed(cfg.seed, rank, cfg.locomotion_task.num_envs);
    t.spec = locomotion_policy_spec(cfg.quadruped.height_scan);
    t.pc = cfg.locomotion_task.ppo;
    fits(locomotion_envs_bytes(cfg, cfg.locomotion_task.num_envs), cfg.locomotion_task.num_envs,
         "locomotion_task.num_envs");
    t.task = std::make_unique<LocomotionTask>(env_cfg);
  } else {
    env_cfg.seed = rank_env_seed(cfg.seed, rank, cfg.num_envs);
    t.spec = carry_policy_spec(cfg, opt.method);
    t.pc = carry_ppo_config(cfg, opt.method);
    auto source = std::make_shared<const CurriculumSource>(cfg, cfg.seed);
    fits(carry_envs_bytes(cfg, *source, cfg.num_envs), cfg.num_envs, "num_envs");
    t.task = std::make_unique<CarryTask>(env_cfg, std::move(source));
  }
  return t;
}

/// Rank 0's bytes of `path` on every rank ("" where rank 0 has no such file); alone: the file's bytes.
std::string rank0_file(const fs::path& path, Distributed* comm) {
  std::string bytes;
  if (!comm || comm->rank() == 0) {
    if (path_kind(path.string(), "checkpoint") != PathKind::kMissing)
      bytes = read_user_file(path.string(), kCheckpointFile);
  }
  if (comm) comm->broadcast_bytes(bytes);
  return bytes;
}

/// Loads rank 0's checkpoint `path` into every rank's `ppo` (other ranks load a temporary copy); returns its
/// iteration.
int load_on_all(Ppo& ppo, const std::string& path, Distributed* comm) {
  if (!comm) return ppo.load(path);
  const std::string bytes = rank0_file(path, comm);
  if (comm->rank() == 0) return ppo.load(path);
  std::error_code ec;
  fs::path tmp_dir = fs::temp_directory_path(ec);
  if (ec) tmp_dir = "/tmp";
  const fs::path copy = tmp_dir / fmt::format("tandem_rank{}_{}.pt", comm->rank(), ::getpid());
  write_file_atomic(copy.string(), bytes);
  const int it = ppo.load(copy.string());
  fs::remove(copy, ec);
  return it;
}

/// Loads what the run starts from (the latest checkpoint on resume, else --init's, else nothing), writing
/// nothing; returns the iteration the run continues after.
int load_start(Ppo& ppo, TrainTask& task, const fs::path& out, const TrainOptions& opt, Distributed* comm,
               const std::optional<PolicySpec>& widen_from) {
  int it0 = 0;
  const int rank = comm ? comm->rank() : 0;
  if (opt.resume) {
    it0 = load_on_all(ppo, (out / kLatest).string(), comm);
    task.load_extra(rank0_file(out / kLevels, comm), static_cast<std::size_t>(rank) * task.num_envs());
  } else if (!opt.init_from.empty() && widen_from) {
    if (comm) throw UserError("--init-widen runs alone, not distributed");
    ppo.load_widened(opt.init_from, *widen_from);
  } else if (!opt.init_from.empty()) {
    load_on_all(ppo, opt.init_from, comm);
  }
  return it0;
}

/// The log's text at the start of a run: its header, or on resume the rows up to the checkpoint.
std::string start_log(const fs::path& out, const TrainOptions& opt, const std::vector<std::string>& term_names,
                      int it0) {
  std::string header;
  for (const std::string& c : train_log_columns(term_names)) header += (header.empty() ? "" : ",") + c;
  const std::string kept = opt.resume ? kept_log(out / kLog, it0) : "";
  return kept.empty() ? header + "\n" : kept;
}

/// Every rank's curriculum levels in rank order (one all-reduce; alone: the task's).
std::vector<double> all_levels(const TrainTask& task, Distributed* comm) {
  const std::vector<double> own = task.levels();
  if (!comm) return own;
  std::vector<double> all(own.size() * comm->world_size(), 0.0);
  std::copy(own.begin(), own.end(), all.begin() + static_cast<std::ptrdiff_t>(own.size() * comm->rank()));
  comm->all_reduce_sum(all);
  return all;
}

void save_checkpoint(const Ppo& ppo, const TrainTask& task, const fs::path& out, int iteration,
                     const std::vector<double>& levels) {
  ppo.save((out / fmt::format("model_{}.pt", iteration)).string(), iteration);
  ppo.save((out / kLatest).string(), iteration);
  task.save_extra(out, ppo, iteration, levels);
}

/// One iteration's rollouts: `steps` steps of every env, the episodes they finished, the returns computed. With
/// `teachers`, every transition is labelled with its teacher's action (DAgger: the student acts).
std::vector<TaskEpisode> collect(Ppo& ppo, TrainTask& task, int steps, std::vector<float>& actions,
                                 Teachers* teachers) {
  std::vector<TaskEpisode> episodes;
  std::vector<float> labels(teachers ? actions.size() : 0);
  std::vector<std::uint8_t> labelled(teachers ? task.num_envs() : 0);
  for (int s = 0; s < steps; ++s) {
    ppo.act(task.observations(), actions.data());
    if (teachers) {
      teachers->label(task.observations(), ppo.spec().obs_dim, task.moving_box_distances(), task.obstacle_distances(),
                      task.goal_distances(), task.goal_yaw_weights(), labels.data(), labelled.data());
      ppo.set_teacher_actions(labels.data(), labelled.data());
    }
    task.step(actions.data());
    ppo.process_env_step(task.rewards(), task.dones(), task.time_outs());
    for (TaskEpisode& e : task.drain()) episodes.push_back(std::move(e));
  }
  ppo.compute_returns(task.observations());
  return episodes;
}

/// The log row of iteration `it` without its timings: episode means, the learner's figures, the task's state;
/// distributed, the episode figures and the task's state are every rank's (one all-reduce), and `stop` is set
/// on every rank when one rank was asked to stop.
TrainLogRow iteration_row(int it, const std::vector<TaskEpisode>& episodes, const PpoUpdateStats& st,
                          const TrainTask& task, std::size_t n_terms, Distributed* comm, bool& stop) {
  // episodes, sums of return, length, success, the terms; mean level, invalid and diverged resets, stop
  std::vector<double> sums(4 + n_terms + 4, 0.0);
  sums[0] = static_cast<double>(episodes.size());
  for (const TaskEpisode& e : episodes) {
    sums[1] += e.episode_return;
    sums[2] += e.length_s;
    sums[3] += e.success;
    for (std::size_t k = 0; k < n_terms; ++k) sums[4 + k] += e.term_sums[k];
  }
  double* tail = sums.data() + 4 + n_terms;
  tail[0] = task.mean_level();
  tail[1] = task.invalid_action_resets();
  tail[2] = task.diverged_resets();
  tail[3] = stop ? 1.0 : 0.0;
  if (comm) {
    comm->all_reduce_sum(sums);
    tail[0] /= comm->world_size();  // equal env counts per rank
  }
  TrainLogRow r;
  r.iteration = it;
  r.episodes = static_cast<int>(sums[0]);
  r.mean_return = sums[1];
  r.mean_episode_length_s = sums[2];
  r.success_rate = sums[3];
  r.term_means.assign(sums.begin() + 4, sums.begin() + 4 + static_cast<std::ptrdiff_t>(n_terms));
  if (r.episodes > 0) {
    const double n = sums[0];
    r.mean_return /= n;
    r.mean_episode_length_s /= n;
    r.success_rate /= n;
    for (double& t : r.term_means) t /= n;
  }
  r.mean_level = tail[0];
  r.value_loss = st.value_loss;
  r.surrogate_loss = st.surrogate_loss;
  r.entropy = st.entropy;
  r.kl = st.kl;
  r.learning_rate = st.learning_rate;
  r.mean_std = st.mean_std;
  r.invalid_action_resets = static_cast<int>(tail[1]);
  r.diverged_resets = static_cast<int>(tail[2]);
  stop = tail[3] > 0.0;
  return r;
}

/// The progress line of row `r`; `samples` is the iteration's env steps over all envs. Every figure is labelled;
/// the episode figures (return, success, episode length, the reward terms' mean episode sums) are over the
/// episodes that ended this iteration, and "--" when none did (as the log's figures leave them out).
void print_progress(const TrainLogRow& r, int max_it, int samples, const std::vector<std::string>& term_names) {
  const bool measured = r.episodes > 0;
  std::string terms;
  for (std::size_t k = 0; k < r.term_means.size() && k < term_names.size(); ++k)
    terms += fmt::format(" {} {:+.2f}", term_names[k], r.term_means[k]);
  const std::string line = fmt::format(
      "it {:5d}/{} | episodes {:4d} | return {:>7} | success {:>4} | level {:5.2f} | ep length {:>6} | "
      "reward terms (episode sums){} | kl {:.4f} lr {:.1e} std {:.2f} | {:6.0f} env-steps/s, update "
      "{:.2f}s ({:.0f} samples/s) | ETA {}",
      r.iteration, max_it, r.episodes, measured ? fmt::format("{:.2f}", r.mean_return) : "--",
      measured ? fmt::format("{:.2f}", r.success_rate) : "--", r.mean_level,
      measured ? fmt::format("{:.1f}s", r.mean_episode_length_s) : "--", measured ? terms : " --", r.kl,
      r.learning_rate, r.mean_std, r.env_steps_per_s, r.update_s, samples / std::max(r.update_s, 1e-9),
      eta_text(r.eta_s));
  const std::string distill = r.distill_loss > 0.0 ? fmt::format(" | distill {:.4f} (moving teacher {:.0f} %)",
                                                                 r.distill_loss, 100.0 * r.moving_teacher_share)
                                                   : "";
  const std::string bound = r.bound_loss > 0.0 ? fmt::format(" | bound {:.4f}", r.bound_loss) : "";
  std::printf("%s%s%s\n", line.c_str(), distill.c_str(), bound.c_str());
  std::fflush(stdout);
}

}  // namespace

std::uint64_t rank_env_seed(std::uint64_t seed, int rank, int num_envs) {
  return seed + static_cast<std::uint64_t>(rank) * static_cast<std::uint64_t>(num_envs);
}

namespace {

/// The spec of the checkpoint at `path` that --init-widen widens to `cfg`'s observation: the longest of
/// observation_prefixes(cfg) it loads as. None is a UserError naming each layout tried and why it failed.
PolicySpec widened_from(const Config& cfg, const std::string& method, const std::string& path) {
  std::string reasons;
  if (auto p = load_as_first_layout(observation_prefixes(cfg), method, path, reasons)) return p->spec;
  throw UserError(fmt::format("--init-widen: checkpoint '{}' is no policy of a shorter observation:{}", path, reasons));
}

}  // namespace

std::vector<TrainLogRow> train_policy(const Config& cfg, const TrainOptions& opt) {
  const auto [max_it, save_interval] = run_length(cfg, opt);
  check_distillation(cfg, opt);
  const fs::path out(opt.out_dir);
  // Distributed: the ranks meet first, so that a rank 0 that refuses the run directory ends every rank's run.
  std::unique_ptr<Distributed> comm;
  if (opt.distributed) comm = Distributed::connect(*opt.distributed);
  const int rank = comm ? comm->rank() : 0, world = comm ? comm->world_size() : 1;
  const bool lead = rank == 0;  // writes the run directory and prints
  const bool quiet = opt.quiet || !lead;
  if (comm) check_same_run(*comm, run_identity(cfg, opt.method, opt.task));  // before anything is written
  if (lead) check_run_dir(opt);
  if (comm) comm->barrier();

  const auto t_start = std::chrono::steady_clock::now();
  const TaskSetup setup = make_task(cfg, opt, rank);
  TrainTask& task = *setup.task;
  Ppo ppo(setup.pc, setup.spec, task.num_envs(), cfg.seed);
  const std::vector<std::string> term_names = task.term_names();
  std::optional<PolicySpec> widen_from;
  if (opt.init_widen && opt.task == "locomotion") {
    if (!cfg.quadruped.height_scan.enabled)
      throw UserError(
          "--init-widen widens a blind locomotion policy to quadruped.height_scan; this config's scan is off");
    HeightScanConfig blind = cfg.quadruped.height_scan;
    blind.enabled = false;
    widen_from = locomotion_policy_spec(blind);
  } else if (opt.init_widen) {
    const bool widens = cfg.observation.motion || cfg.observation.waypoint_distance || cfg.observation.goal_yaw;
    if (opt.task != "carry" || !widens)
      throw UserError(
          "--init-widen widens a carry policy to observation.motion, observation.waypoint_distance or "
          "observation.goal_yaw; this run is " +
          opt.task + " / " + opt.method + (widens ? "" : " with none of them"));
    widen_from = widened_from(cfg, opt.method, opt.init_from);
  }
  const int it0 = load_start(ppo, task, out, opt, comm.get(), widen_from);
  std::unique_ptr<Teachers> teachers;
  if (!opt.teacher.empty())
    teachers = std::make_unique<Teachers>(cfg, opt.teacher, opt.teacher_moving, task.num_envs());
  ppo.set_distributed(comm.get());  // rank 0's parameters on every rank
  // Every check has passed: only now is the run directory touched (on rank 0), and undone if the run fails to
  // start.
  std::optional<RunStart> started;
  if (lead) {
    started.emplace(out, make_run_dir(out, opt));
    for (const auto& [name, text] : opt.start_files) write_atomically(started->file(name), text);
    const std::string log = start_log(out, opt, term_names, it0);
    write_atomically(started->file(kLog), log);
    // The config as resolved (overlays and --set applied), so that the run directory alone reproduces the run.
    if (!opt.resume)
      write_atomically(started->file("config.yaml"), "# resolved from " + cfg.source + "\n" + cfg.resolved_yaml + "\n");
  }

  task.reset();
  std::vector<float> actions(static_cast<std::size_t>(task.num_envs()) * setup.spec.action_dim);
  std::vector<TrainLogRow> rows;
  const int steps = setup.pc.num_steps_per_env;
  const int all_envs = task.num_envs() * world;
  double iter_time_sum = 0.0;
  if (!quiet)
    std::printf(
        "training %s (%s task) with %s: %d envs x %d steps per iteration, iterations %d..%d, %d env threads%s\n",
        out.string().c_str(), opt.task.c_str(), opt.method.c_str(), all_envs, steps, it0 + 1, max_it,
        task.num_threads(), world > 1 ? fmt::format(" per rank, {} ranks", world).c_str() : "");
  int it = it0;
  while (it < max_it) {
    const auto t_iter = std::chrono::steady_clock::now();
    const std::vector<TaskEpisode> episodes = collect(ppo, task, steps, actions, teachers.get());
    const double collect_s = since(t_iter);
    const auto t_update = std::chrono::steady_clock::now();
    ppo.set_critic_only(it < setup.pc.critic_warmup_iterations);
    const PpoUpdateStats st = ppo.update();
    const double update_s = since(t_update);
    ++it;

    bool stopping = opt.stop && opt.stop->load();
    TrainLogRow r = iteration_row(it, episodes, st, task, term_names.size(), comm.get(), stopping);
    r.collect_s = collect_s;
    r.update_s = update_s;
    r.distill_loss = st.distill_loss;
    r.bound_loss = st.bound_loss;
    if (teachers) {
      const auto [moving, all] = teachers->take_counts();
      r.moving_teacher_share = all > 0 ? static_cast<double>(moving) / all : 0.0;
    }
    r.env_steps_per_s = static_cast<double>(all_envs) * steps / collect_s;
    iter_time_sum += since(t_iter);
    r.elapsed_s = since(t_start);
    r.eta_s = iter_time_sum / (it - it0) * (max_it - it);
    r.peak_rss_mib = peak_rss_mib();
    if (lead) append_to_file((out / kLog).string(), csv_row(r));
    if (started) started->done();  // the run has trained: what it wrote stays
    rows.push_back(r);
    if (!quiet) print_progress(r, max_it, all_envs * steps, term_names);
    if (it % save_interval == 0 || it == max_it || stopping) {
      const std::vector<double> levels = all_levels(task, comm.get());
      if (lead) save_checkpoint(ppo, task, out, it, levels);
    }
    if (stopping) {
      if (!quiet) std::printf("stopped at iteration %d; checkpoint %s\n", it, (out / kLatest).string().c_str());
      break;
    }
  }
  if (started) started->done();
  if (opt.final_parameters) *opt.final_parameters = ppo.flat_parameters();
  return rows;
}

}  // namespace tandem
