#include "env/memory_budget.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "env/locomotion_env.h"
#include "env/observation.h"
#include "sim/quadruped.h"
#include "sim/world.h"

namespace tandem {

namespace {

/// An env's own state beside its MuJoCo world (episode, low level, reward table, scratch, the batch's
/// observation row): observation-sized buffers plus a fixed part, measured with `tandem bench env`.
constexpr std::size_t kEnvFixedBytes = 48 * 1024;
constexpr std::size_t kEnvObsCopies = 8;

constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

/// The first number after `key` in the text file at `path` (e.g. "MemAvailable:" of /proc/meminfo), or -1.
long long number_after(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  for (std::string word; in >> word;)
    if (word == key) {
      long long v = -1;
      in >> v;
      return in ? v : -1;
    }
  return -1;
}

/// The whole first line of `path` as a number, or -1 ("max", unreadable).
long long number_in(const std::string& path) {
  std::ifstream in(path);
  long long v = -1;
  in >> v;
  return in ? v : -1;
}

/// The cgroup v2 directory of this process under /sys/fs/cgroup ("" when unknown).
std::string cgroup_dir() {
  std::ifstream in("/proc/self/cgroup");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("0::", 0) == 0) return "/sys/fs/cgroup" + line.substr(3);
  return "";
}

}  // namespace

std::size_t mujoco_world_bytes(const mjModel* model) {
  TANDEM_CHECK(model != nullptr, "mujoco_world_bytes needs a model");
  mjData* d = mj_makeData(model);
  TANDEM_CHECK(d != nullptr, "mj_makeData failed on one env's world");
  const std::size_t data =
      sizeof(mjData) + static_cast<std::size_t>(d->nbuffer) + static_cast<std::size_t>(d->nstack) * sizeof(mjtNum);
  mj_deleteData(d);
  return static_cast<std::size_t>(mj_sizeModel(model)) + data;
}

std::size_t carry_env_bytes(const Config& cfg, const mjModel* prototype) {
  const std::size_t obs = static_cast<std::size_t>(ObsLayout::from_config(cfg.observation).dim()) * sizeof(float);
  return mujoco_world_bytes(prototype) + kEnvObsCopies * obs + kEnvFixedBytes;
}

std::size_t carry_envs_bytes(const Config& cfg, const EpisodeSource& source, int num_envs) {
  const auto prototype = compile_world_model(source.world_spec(cfg));
  return carry_env_bytes(cfg, prototype.get()) * static_cast<std::size_t>(std::max(num_envs, 0));
}

std::size_t locomotion_env_bytes(const mjModel* prototype) { return mujoco_world_bytes(prototype) + kEnvFixedBytes; }

std::size_t locomotion_envs_bytes(const Config& cfg, int num_envs) {
  const auto prototype = locomotion_task_model(cfg);
  return locomotion_env_bytes(prototype.get()) * static_cast<std::size_t>(std::max(num_envs, 0));
}

std::size_t rollout_buffer_bytes(int envs, int steps, int obs_dim, int action_dim) {
  // Per transition: the observation, its mirror and the update's copy of both; sample, mean, log-std and the
  // teacher's label (distillation) per action entry; log-probabilities, values, rewards, advantages, returns, the
  // done flag and the label's mask.
  const std::size_t per_transition =
      (4 * static_cast<std::size_t>(obs_dim) + 4 * static_cast<std::size_t>(action_dim) + 8) * sizeof(float);
  return per_transition * static_cast<std::size_t>(std::max(envs, 0)) * static_cast<std::size_t>(std::max(steps, 0));
}

std::size_t available_memory_bytes() {
  long long avail = number_after("/proc/meminfo", "MemAvailable:");
  if (avail >= 0) avail *= 1024;  // kB
  const std::string dir = cgroup_dir();
  for (const std::string& d : {dir, std::string("/sys/fs/cgroup")}) {
    if (d.empty()) continue;
    const long long max = number_in(d + "/memory.max"), current = number_in(d + "/memory.current");
    if (max > 0 && current >= 0) {
      const long long left = std::max(0LL, max - current);
      avail = avail < 0 ? left : std::min(avail, left);
      break;
    }
  }
  return avail < 0 ? std::numeric_limits<std::size_t>::max() : static_cast<std::size_t>(avail);
}

void require_memory(std::size_t bytes, const std::string& what, const std::string& detail) {
  const std::size_t available = available_memory_bytes();
  if (bytes <= available) return;
  throw UserError(
      fmt::format("{} needs about {:.1f} GiB{}, more than the {:.1f} GiB this machine has available "
                  "(MemAvailable; the cgroup's limit where one is set)",
                  what, bytes / kGiB, detail.empty() ? "" : " (" + detail + ")", available / kGiB));
}

}  // namespace tandem
