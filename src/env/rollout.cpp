#include "env/rollout.h"

#include <algorithm>
#include <cmath>

namespace tandem {

RolloutRecorder::RolloutRecorder(const CarryEnv& env, bool record_state) : record_state_(record_state) {
  for (const RewardTerm& t : env.reward_terms()) out_.term_names.push_back(t.name);
  record(env, 0.0);
}

void RolloutRecorder::record(const CarryEnv& env, double reward) {
  RolloutSample s;
  s.t = env.episode_time();
  s.object = env.world().object_pose();
  s.base1 = env.world().base_pose(0);
  s.base2 = env.world().base_pose(1);
  s.action = env.applied_action();
  s.reward = reward;
  s.d_min = env.d_min();
  s.contact_force = env.contact_forces();
  s.bar_force = env.bar_constraint_force();
  s.next_waypoint = env.next_waypoint();
  if (record_state_) {
    const mjModel* m = env.world().model();
    s.qpos.assign(env.world().data()->qpos, env.world().data()->qpos + m->nq);
  }
  out_.samples.push_back(s);
}

RolloutResult RolloutRecorder::finish(const CarryEnv& env, const EpisodeLog& log) {
  RolloutResult out = std::move(out_);
  out.reason = log.reason;
  out.success = log.success;
  out.collision_free = log.success && log.contact_steps == 0;
  out.obstacle_free = log.success && log.obstacle_contact_steps == 0;
  out.ground_contact_steps = log.ground_contact_steps;
  out.time_s = env.episode_time();
  out.episode_return = log.episode_return;
  out.term_sums = log.term_sums;
  measure_path_lengths(out);
  return out;
}

void measure_path_lengths(RolloutResult& r) {
  r.length_agent1 = r.length_agent2 = r.length_object = 0.0;
  r.turn_agent1 = r.turn_agent2 = 0.0;
  for (std::size_t k = 1; k < r.samples.size(); ++k) {
    const RolloutSample &a = r.samples[k - 1], &b = r.samples[k];
    r.length_agent1 += (b.base1.position() - a.base1.position()).norm();
    r.length_agent2 += (b.base2.position() - a.base2.position()).norm();
    r.length_object += (b.object.position() - a.object.position()).norm();
    r.turn_agent1 += std::abs(wrap_angle(b.base1.yaw - a.base1.yaw));
    r.turn_agent2 += std::abs(wrap_angle(b.base2.yaw - a.base2.yaw));
  }
}

RolloutResult run_rollout(const Config& cfg, std::shared_ptr<const EpisodeSource> source, const Policy& policy,
                          std::uint64_t seed, bool record_state, const BeforeDecision& before) {
  const auto prototype = compile_world_model(source->world_spec(cfg));
  CarryEnv env(cfg, source, prototype, 0, seed);
  env.set_auto_reset(false);
  std::vector<float> obs(env.obs_dim());
  env.reset(obs.data());
  RolloutRecorder rec(env, record_state);
  for (;;) {
    if (before) before(env);
    const std::array<float, 6> a = policy(obs.data());
    const StepResult r = env.step(a.data(), obs.data());
    rec.record(env, r.reward);
    if (r.done()) break;
  }
  return rec.finish(env, *env.take_finished_episode());
}

}  // namespace tandem
