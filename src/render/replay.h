#pragma once
// A recorded rollout as the renderer replays it: the world's MJCF, the full qpos at the control rate, the object
// pose, the boxes (static ones once, moving ones per sample) and the waypoints. `tandem rollout` writes it into
// its output directory (replay.json and world.xml) and `tandem render --replay DIR` reads it back.
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "core/geometry.h"
#include "env/episode_source.h"
#include "env/rollout.h"
#include "terrain/terrain.h"

namespace tandem {

/// One recorded high-level step of a replay.
struct ReplaySample {
  double t;                  ///< episode time [s]
  SE2 object;                ///< object frame in world
  int next_waypoint;         ///< index into {start, waypoints...} of the next waypoint (RolloutSample's)
  std::vector<double> qpos;  ///< the world's full qpos
  std::vector<Box> moving;   ///< moving boxes at t
};

/// A whole replay (see the file comment).
struct Replay {
  std::string scenario, method;
  std::string world_mjcf;       ///< the world the qpos belong to (its box slots are not drawn)
  double bar_height;            ///< height of the object frame [m]
  double R_wp;                  ///< waypoint radius [m]
  std::vector<Box> boxes;       ///< static boxes
  std::vector<Vec2> waypoints;  ///< in order, the last is the goal
  std::vector<ReplaySample> samples;
  /// Episode time of the last sample [s].
  double duration() const { return samples.empty() ? 0.0 : samples.back().t; }
};

/// The replay of a rollout recorded with its state (run_rollout's record_state) on `source`'s world.
Replay make_replay(const Config& cfg, const EpisodeSource& source, const std::vector<Vec2>& waypoints,
                   const RolloutResult& r, const std::string& scenario, const std::string& method);

/// Writes DIR/replay.json and DIR/world.xml (DIR must exist); a failure is a UserError naming the file.
void write_replay(const std::string& dir, const Replay& replay);
/// Reads what write_replay wrote; a missing or malformed file is a UserError naming it.
Replay read_replay(const std::string& dir);

/// The replay's state at time `t` (clamped to the recording): qpos linearly interpolated between the samples
/// around t (free-joint and ball quaternions renormalised) into `qpos` (m->nq entries), the object pose
/// interpolated into `object` and the boxes and next waypoint of the earlier sample. Returns that sample's index.
int replay_state_at(const Replay& replay, const mjModel* m, double t, double* qpos, SE2* object);

}  // namespace tandem
