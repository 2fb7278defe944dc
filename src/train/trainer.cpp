#include "train/trainer.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/process.h"
#include "env/observation.h"
#include "env/vec_env.h"
#include "rl/ppo.h"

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

void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw UserError(fmt::format("cannot write {}", tmp.string()));
    out << text;
  }
  fs::rename(tmp, path);
}

std::string csv_row(const TrainLogRow& r) {
  std::string s = fmt::format("{},{:.6g},{:.4g},{:.4g},{:.4g},{}", r.iteration, r.mean_return, r.mean_episode_length_s,
                              r.success_rate, r.mean_level, r.episodes);
  for (double t : r.term_means) s += fmt::format(",{:.6g}", t);
  s += fmt::format(",{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.1f},{:.3f},{:.3f},{:.1f},{:.1f},{:.1f},{},{}\n",
                   r.value_loss, r.surrogate_loss, r.entropy, r.kl, r.learning_rate, r.mean_std, r.env_steps_per_s,
                   r.collect_s, r.update_s, r.elapsed_s, r.eta_s, r.peak_rss_mib, r.invalid_action_resets,
                   r.diverged_resets);
  return s;
}

// Keeps the log rows up to the checkpoint's iteration (a resumed run rewrites what came after it).
std::string kept_log(const fs::path& path, int checkpoint_iteration) {
  std::ifstream in(path);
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
  return fmt::format("carry-v1:obs{}:hmap{}x{}@{}:act{}{}", l.dim(), l.nx, l.ny, l.h_res, ObsLayout::kActionDim,
                     method == "mappo" ? ":mappo" : "");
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
  return spec;
}

PpoConfig carry_ppo_config(const Config& cfg, const std::string& method) {
  check_method(method);
  PpoConfig c = cfg.ppo;
  if (method == "mappo") c.value_normalization = true;
  return c;
}

std::vector<std::string> train_log_columns(const std::vector<std::string>& term_names) {
  std::vector<std::string> c = {"iteration", "mean_return", "mean_episode_length_s", "success_rate", "mean_level",
                                "episodes"};
  for (const std::string& t : term_names) c.push_back("term_" + t);
  for (const char* k : {"value_loss", "surrogate_loss", "entropy", "kl", "learning_rate", "mean_std",
                        "env_steps_per_s", "collect_s", "update_s", "elapsed_s", "eta_s", "peak_rss_mib",
                        "invalid_action_resets", "diverged_resets"})
    c.push_back(k);
  return c;
}

std::vector<TrainLogRow> train_policy(const Config& cfg, const TrainOptions& opt) {
  check_method(opt.method);
  const int max_it = opt.max_iterations > 0 ? opt.max_iterations : cfg.train.max_iterations;
  const fs::path out(opt.out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw UserError(fmt::format("cannot create {}: {}", out.string(), ec.message()));
  if (opt.resume && !fs::exists(out / kLatest))
    throw UserError(fmt::format("--resume: no checkpoint {} to resume from", (out / kLatest).string()));

  const auto t_start = std::chrono::steady_clock::now();
  auto source = std::make_shared<const CurriculumSource>(cfg, cfg.seed);
  VecEnv venv(cfg, source, cfg.num_envs, cfg.num_threads);
  const PolicySpec spec = carry_policy_spec(cfg, opt.method);
  TANDEM_CHECK(spec.obs_dim == venv.obs_dim() && spec.action_dim == VecEnv::action_dim(),
               "the policy spec does not match the env");
  Ppo ppo(carry_ppo_config(cfg, opt.method), spec, cfg.num_envs, cfg.seed);
  std::vector<std::string> term_names;
  for (const RewardTerm& t : venv.env(0).reward_terms()) term_names.push_back(t.name);

  int it0 = 0;
  if (opt.resume) {
    it0 = ppo.load((out / kLatest).string());
    std::ifstream lv(out / kLevels);
    for (int i = 0, l; i < venv.num_envs() && (lv >> l); ++i)
      if (l >= 0 && l < source->num_levels()) venv.env(i).set_level(l);
  }
  {
    std::string header;
    for (const std::string& c : train_log_columns(term_names)) header += (header.empty() ? "" : ",") + c;
    const std::string kept = opt.resume ? kept_log(out / kLog, it0) : "";
    write_atomically(out / kLog, kept.empty() ? header + "\n" : kept);
  }
  std::ofstream log(out / kLog, std::ios::app);
  if (!cfg.source.empty() && fs::exists(cfg.source) && !opt.resume) fs::copy_file(cfg.source, out / "config.yaml", fs::copy_options::overwrite_existing);

  auto save = [&](int iteration) {
    ppo.save((out / fmt::format("model_{}.pt", iteration)).string(), iteration);
    ppo.save((out / kLatest).string(), iteration);
    std::string levels;
    for (int i = 0; i < venv.num_envs(); ++i) levels += fmt::format("{}\n", venv.env(i).level());
    write_atomically(out / kLevels, levels);
  };

  venv.reset();
  std::vector<float> actions(static_cast<std::size_t>(venv.num_envs()) * VecEnv::action_dim());
  std::vector<TrainLogRow> rows;
  const int steps = cfg.ppo.num_steps_per_env;
  double iter_time_sum = 0.0;
  if (!opt.quiet)
    std::printf("training %s with %s: %d envs x %d steps per iteration, iterations %d..%d, %d env threads\n",
                out.string().c_str(), opt.method.c_str(), venv.num_envs(), steps, it0 + 1, max_it, venv.num_threads());
  int it = it0;
  while (it < max_it) {
    const auto t_iter = std::chrono::steady_clock::now();
    std::vector<EpisodeLog> episodes;
    for (int s = 0; s < steps; ++s) {
      ppo.act(venv.observations(), actions.data());
      venv.step(actions.data());
      ppo.process_env_step(venv.rewards(), venv.dones(), venv.time_outs());
      for (EpisodeLog& e : venv.drain_episode_logs()) episodes.push_back(std::move(e));
    }
    ppo.compute_returns(venv.observations());
    const double collect_s = since(t_iter);
    const auto t_update = std::chrono::steady_clock::now();
    const PpoUpdateStats st = ppo.update();
    ++it;

    TrainLogRow r;
    r.iteration = it;
    r.collect_s = collect_s;
    r.update_s = since(t_update);
    r.env_steps_per_s = static_cast<double>(venv.num_envs()) * steps / collect_s;
    r.episodes = static_cast<int>(episodes.size());
    r.term_means.assign(term_names.size(), 0.0);
    for (const EpisodeLog& e : episodes) {
      r.mean_return += e.episode_return;
      r.mean_episode_length_s += e.steps / cfg.sim.hl_rate_hz;
      r.success_rate += e.success;
      for (std::size_t k = 0; k < term_names.size(); ++k) r.term_means[k] += e.term_sums[k];
    }
    if (!episodes.empty()) {
      const double n = static_cast<double>(episodes.size());
      r.mean_return /= n;
      r.mean_episode_length_s /= n;
      r.success_rate /= n;
      for (double& t : r.term_means) t /= n;
    }
    r.mean_level = venv.mean_level();
    r.value_loss = st.value_loss;
    r.surrogate_loss = st.surrogate_loss;
    r.entropy = st.entropy;
    r.kl = st.kl;
    r.learning_rate = st.learning_rate;
    r.mean_std = st.mean_std;
    r.invalid_action_resets = venv.invalid_action_resets();
    r.diverged_resets = venv.diverged_resets();
    iter_time_sum += since(t_iter);
    r.elapsed_s = since(t_start);
    r.eta_s = iter_time_sum / (it - it0) * (max_it - it);
    r.peak_rss_mib = peak_rss_mib();
    log << csv_row(r);
    log.flush();
    rows.push_back(r);
    if (!opt.quiet) {
      std::string terms;
      for (double t : r.term_means) terms += fmt::format(" {:+.2f}", t);
      std::printf("it %5d/%d | return %7.2f | success %4.2f | level %5.2f | ep %5.1fs | terms%s | kl %.4f lr %.1e std "
                  "%.2f | %6.0f env-steps/s, update %.2fs (%.0f samples/s) | ETA %s\n",
                  it, max_it, r.mean_return, r.success_rate, r.mean_level, r.mean_episode_length_s, terms.c_str(), r.kl,
                  r.learning_rate, r.mean_std, r.env_steps_per_s, r.update_s,
                  venv.num_envs() * steps / std::max(r.update_s, 1e-9), eta_text(r.eta_s).c_str());
      std::fflush(stdout);
    }
    const bool stopping = opt.stop && opt.stop->load();
    if (it % cfg.train.save_interval == 0 || it == max_it || stopping) save(it);
    if (stopping) {
      if (!opt.quiet) std::printf("stopped at iteration %d; checkpoint %s\n", it, (out / kLatest).string().c_str());
      break;
    }
  }
  return rows;
}

}  // namespace tandem
