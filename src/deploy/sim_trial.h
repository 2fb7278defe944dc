#pragma once
// One simulated trial driven through the deploy pipeline (`tandem eval --perception`): the simulator's state becomes
// what the robots would publish (OnboardSensing, or exact values in the privileged mode), every input is delayed by
// the end-to-end latency, and the pipeline builds the observation and the commands instead of CarryEnv.
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "deploy/pipeline.h"
#include "deploy/sim_sensing.h"
#include "env/carry_env.h"

namespace tandem {

/// What the pipeline perceives: the simulator's exact poses and height map, or the simulated onboard sensors.
enum class Perception { kPrivileged, kOnboard };
/// "privileged" or "onboard".
const char* perception_name(Perception p);
/// Parses a perception name; anything else is a UserError naming it.
Perception parse_perception(const std::string& name);

/// Accuracy and watchdog statistics of deployed trials (summed; merge() adds another's).
struct DeployStats {
  long estimates = 0;                                         ///< object-frame estimates compared with the simulator's
  double sum_position_error = 0.0, max_position_error = 0.0;  ///< |r_obj estimate - r_obj true| [m]
  double sum_yaw_error = 0.0, max_yaw_error = 0.0;            ///< |yaw_obj estimate - yaw_obj true| [rad]
  long cells = 0;                           ///< observed submap cells compared with the true height map
  long cells_within = 0;                    ///< of those, within kMapTolerance of it
  long unknown_cells = 0;                   ///< cells no robot had measured (filled with deploy.map.unknown_height)
  long decisions = 0, stopped = 0;          ///< decisions, and those the watchdog (or a bad action) commanded zero
  double sum_max_age = 0.0, max_age = 0.0;  ///< the oldest input's age per decision [s]
  void merge(const DeployStats& o);
};
/// A submap cell counts as right within this of the true height [m].
inline constexpr double kMapTolerance = 0.1;

/// One trial's deploy pipeline and sensors.
class DeployedTrial {
 public:
  /// The watchdog's latency allowance (deploy.watchdog_latency_allowance_s) is `latency_s`: it stops on inputs late
  /// beyond the latency simulated.
  DeployedTrial(const Config& cfg, std::shared_ptr<const EpisodeSource> source, Perception perception, double latency_s,
                std::uint64_t seed);
  /// Starts over for the env's new episode (call after env.reset). The pipeline sees and acts in observation.turn's
  /// frame, so the simulated world is set to take plain actions (CarryEnv::set_frame_turns(false)).
  void reset(CarryEnv& env);
  /// Senses the env's current state, delivers what the latency lets through, and writes the pipeline's observation
  /// (the env's layout); when the watchdog stops, `obs` is zeros and act() commands zero.
  void observe(const CarryEnv& env, float* obs);
  /// The action the env applies: the pipeline's clamped object-frame action (zeros when stopped).
  std::array<float, 6> act(const CarryEnv& env, const float* raw);
  /// Hands a global route to the pipeline (DeployPipeline::set_route).
  void set_route(std::vector<Vec2> route, double lookahead);
  /// Where the deployed system believes the object is (its last observation's estimate, world frame), and the
  /// waypoint its command aims at next: what a route is re-planned from.
  SE2 estimated_object() const { return pipeline_->object_state_now().object; }
  int next_waypoint() const;
  const DeployStats& stats() const { return stats_; }
  const DeployPipeline& pipeline() const { return *pipeline_; }
  /// Mutable access for benchmarks that call the pipeline directly.
  DeployPipeline& mutable_pipeline() { return *pipeline_; }

 private:
  struct Snapshot {
    double stamp;
    std::array<RobotEstimate, 2> robots;
    std::array<std::optional<std::vector<HeightSample>>, 2> scans;
    std::optional<std::vector<float>> height_map;
    SE2 true_object;
  };
  std::vector<Box> boxes_at(double t) const;
  std::vector<Box> moving_at(double t) const;
  Snapshot sense(const CarryEnv& env);

  Config cfg_;
  std::shared_ptr<const EpisodeSource> source_;
  Perception perception_;
  double latency_s_;
  ObsLayout layout_;
  OnboardSensing sensing_;
  std::unique_ptr<DeployPipeline> pipeline_;
  std::deque<Snapshot> in_flight_;
  std::optional<SE2> delivered_true_object_;
  long last_scan_ = -1;
  DeployStats stats_;
  std::vector<float> truth_;
};

}  // namespace tandem
