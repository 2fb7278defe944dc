// Relief in MuJoCo as geometry or as a height field: the cost of one physics step of the full-body robot standing
// on a staircase built either way (issue 25: "measure which steps faster"), beside the same robot on the flat floor
// (the reference, in the same run). The robot holds its nominal stance under a joint PD loop on a 1.2 m landing of a
// staircase of 0.30 m runs and 0.12 m rises; every variant has the same treads. Run: build/tandem_benchmarks --benchmark_filter=Relief
#include <benchmark/benchmark.h>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "config/config.h"
#include "sim/quadruped.h"
#include "sim/world.h"

namespace tandem {
namespace {

/// The staircase: `steps` treads of `run` x `width` [m], each `rise` above the last, from x = `x0` on; tread
/// `landing_tread` is a landing `landing_run` long.
struct Stairs {
  int steps = 8, landing_tread = 4;
  double run = 0.30, landing_run = 1.2, rise = 0.12, width = 2.0, x0 = -1.5;
  /// Where tread k (1-based) starts.
  double tread_start(int k) const { return x0 + (k - 1) * run + (k > landing_tread ? landing_run - run : 0.0); }
  double tread_length(int k) const { return k == landing_tread ? landing_run : run; }
  double length() const { return tread_start(steps) + run - x0; }
  double tread_height(double x) const {
    int k = 0;
    while (k < steps && x >= tread_start(k + 1)) ++k;
    return rise * k;
  }
};

enum class Relief { kFlat, kBoxes, kHeightField };

const Config& config() {
  static const Config cfg = load_config(std::string(TANDEM_SOURCE_DIR) + "/configs/paper.yaml");
  return cfg;
}

/// Height-field cells per metre (2 cm: a step edge within one cell).
constexpr double kHfieldCellsPerMetre = 50.0;

/// The single-robot MJCF of the locomotion task with the staircase added as `relief`.
std::string relief_mjcf(Relief relief, const Stairs& s) {
  const Config& cfg = config();
  std::string x = locomotion_task_mjcf(cfg.quadruped, cfg.system, cfg.sim.dt, 0.0);
  const std::string env = fmt::format("contype=\"{}\" conaffinity=\"{}\"", kEnvironmentContype, kEnvironmentConaffinity);
  std::string geoms;
  if (relief == Relief::kBoxes) {
    // One solid block per tread, from the floor up to its height (the way a staircase is built from boxes).
    for (int k = 1; k <= s.steps; ++k) {
      const double h = k * s.rise, len = s.tread_length(k), cx = s.tread_start(k) + 0.5 * len;
      geoms += fmt::format("<geom type=\"box\" pos=\"{} 0 {}\" size=\"{} {} {}\" {}/>\n", cx, 0.5 * h, 0.5 * len,
                           0.5 * s.width, 0.5 * h, env);
    }
  } else if (relief == Relief::kHeightField) {
    const double length = s.length() + 1.0;
    const int nrow = static_cast<int>(std::lround(s.width * kHfieldCellsPerMetre)) + 1;
    const int ncol = static_cast<int>(std::lround(length * kHfieldCellsPerMetre)) + 1;
    x.replace(x.find("<worldbody>"), 11,
              fmt::format("<asset><hfield name=\"relief\" nrow=\"{}\" ncol=\"{}\" size=\"{} {} {} 0.05\"/></asset>\n"
                          "<worldbody>",
                          nrow, ncol, 0.5 * length, 0.5 * s.width, s.steps * s.rise));
    geoms += fmt::format("<geom type=\"hfield\" hfield=\"relief\" pos=\"{} 0 0\" {}/>\n", s.x0 + 0.5 * length - 0.5, env);
  }
  const std::size_t floor_end = x.find("/>\n", x.find("name=\"floor\"")) + 3;
  x.insert(floor_end, geoms);
  return x;
}

/// Fills the height field's elevations (fractions of its top) with the treads, in world x.
void fill_heightfield(mjModel* m, const Stairs& s) {
  if (m->nhfield == 0) return;
  const int nrow = m->hfield_nrow[0], ncol = m->hfield_ncol[0];
  const double half_x = m->hfield_size[0], top = m->hfield_size[2];
  double cx = 0.0;
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_type[g] == mjGEOM_HFIELD) cx = m->geom_pos[3 * g];
  for (int r = 0; r < nrow; ++r)
    for (int c = 0; c < ncol; ++c) {
      const double wx = cx - half_x + 2.0 * half_x * c / (ncol - 1);
      m->hfield_data[r * ncol + c] = static_cast<float>(s.tread_height(wx) / top);
    }
}

/// Steps the robot standing on the staircase under a joint PD loop towards the nominal stance (reset every
/// kStepsPerReset steps); reports contacts per step and the resets that found it fallen.
void run_relief(benchmark::State& state, Relief relief) {
  const Config& cfg = config();
  const Stairs stairs;
  std::string error;
  const std::string xml = relief_mjcf(relief, stairs);
  std::shared_ptr<const mjModel> compiled = try_compile_mjcf_model(xml, error);
  if (!compiled) {
    state.SkipWithError(("MJCF did not compile: " + error).c_str());
    return;
  }
  mjModel* m = mj_copyModel(nullptr, compiled.get());
  fill_heightfield(m, stairs);
  mjData* d = mj_makeData(m);
  const RobotIndex robot = RobotIndex::find(m, "r1_", "base1");
  const auto q_nominal = nominal_joint_angles(cfg.quadruped);
  // The robot stands in the middle of the landing, facing up the stairs, the step edges 0.6 m before and behind its
  // base; on the flat floor at the same place.
  const double x = stairs.tread_start(stairs.landing_tread) + 0.5 * stairs.landing_run;
  const double ground = relief == Relief::kFlat ? 0.0 : stairs.tread_height(x);
  const auto reset = [&] {
    mj_resetData(m, d);
    place_robot(d, robot, x, 0.0, ground + cfg.quadruped.stand_height, 0.0, q_nominal);
    mj_forward(m, d);
  };
  reset();
  constexpr int kStepsPerReset = 2000;
  long steps = 0, contacts = 0, fallen = 0;
  for (auto _ : state) {
    for (int j = 0; j < kNumJoints; ++j) {
      const double q = d->qpos[robot.qpos[j]], qd = d->qvel[robot.dof[j]];
      d->ctrl[robot.actuator[j]] = std::clamp(cfg.quadruped.kp * (q_nominal[j] - q) - cfg.quadruped.kd * qd,
                                              -cfg.quadruped.torque_limit, cfg.quadruped.torque_limit);
    }
    mj_step(m, d);
    contacts += d->ncon;
    if (++steps % kStepsPerReset == 0) {
      if (d->xpos[3 * robot.base_body + 2] < ground + 0.5 * cfg.quadruped.stand_height) ++fallen;
      reset();
    }
  }
  state.counters["contacts_per_step"] = static_cast<double>(contacts) / std::max(steps, 1L);
  state.counters["fallen_resets"] = static_cast<double>(fallen);
  mj_deleteData(d);
  mj_deleteModel(m);
}

void BM_ReliefFlatFloor(benchmark::State& state) { run_relief(state, Relief::kFlat); }
void BM_ReliefStairsAsBoxes(benchmark::State& state) { run_relief(state, Relief::kBoxes); }
void BM_ReliefStairsAsHeightField(benchmark::State& state) { run_relief(state, Relief::kHeightField); }
BENCHMARK(BM_ReliefFlatFloor);
BENCHMARK(BM_ReliefStairsAsBoxes);
BENCHMARK(BM_ReliefStairsAsHeightField);

}  // namespace
}  // namespace tandem
