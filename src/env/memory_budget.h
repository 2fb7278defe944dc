#pragma once
// The memory a batch of envs asks for, computed before any of it is allocated, against what the machine has
// available: a request that cannot fit is a UserError naming the key or flag that set the env count, not an
// abort inside MuJoCo's allocator (or the kernel's OOM killer) halfway through building the envs.
#include <mujoco/mujoco.h>

#include <cstddef>
#include <string>

#include "config/config.h"
#include "env/episode_source.h"

namespace tandem {

/// Bytes one env's MuJoCo world holds: its copy of `model` and an mjData (struct, buffer and stack).
std::size_t mujoco_world_bytes(const mjModel* model);

/// Bytes one carrying env of `cfg` on the compiled world `prototype` holds: its MuJoCo world plus its own state
/// and observation buffers.
std::size_t carry_env_bytes(const Config& cfg, const mjModel* prototype);

/// Bytes `num_envs` carrying envs of `cfg` on `source` hold (compiles the world of source.world_spec(cfg)).
std::size_t carry_envs_bytes(const Config& cfg, const EpisodeSource& source, int num_envs);

/// Bytes one locomotion-task env on the compiled world `prototype` holds.
std::size_t locomotion_env_bytes(const mjModel* prototype);

/// Bytes `num_envs` locomotion-task envs of `cfg` hold (compiles the locomotion task's world).
std::size_t locomotion_envs_bytes(const Config& cfg, int num_envs);

/// Bytes of a PPO rollout of `envs` x `steps` transitions of `obs_dim` observations and `action_dim` actions:
/// the buffer (observations, their mirror, actions, Gaussian parameters, teacher labels, values, returns) and the
/// update's copy.
std::size_t rollout_buffer_bytes(int envs, int steps, int obs_dim, int action_dim);

/// The memory this process may still allocate, bytes: MemAvailable of /proc/meminfo, capped by the cgroup's
/// memory.max less its memory.current where one is set; SIZE_MAX when neither can be read.
std::size_t available_memory_bytes();

/// Refuses `bytes` when it exceeds the memory available (UserError "`what` needs about X GiB (`detail`), more
/// than the Y GiB this machine has available"); passes when the available memory cannot be read.
void require_memory(std::size_t bytes, const std::string& what, const std::string& detail = "");

}  // namespace tandem
