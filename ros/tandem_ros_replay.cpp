// tandem_ros_replay: the in-process check of tandem_ros. Feeds the inputs a tandem_ros ~record holds, in the order
// the node took them, to tandem's DeployPipeline (C++20, directly, not through tandem_bridge.h) with the same frozen
// actor and watchdog latency allowance (the record's 'L' line), decides at the node's decision times and compares
// every command with the node's. Exit 0 when all match
// within the tolerance, 1 when one does not, 2 on bad input.
//   tandem_ros_replay CONFIG POLICY RECORD [TOLERANCE (default 1e-5)]
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "config/config.h"
#include "core/error.h"
#include "core/io.h"
#include "core/mlp.h"
#include "deploy/pipeline.h"

namespace {

using namespace tandem;

int replay(const std::string& config_path, const std::string& policy_path, const std::string& record, double tol) {
  Config cfg = load_config(config_path);
  const MlpPolicy policy = MlpPolicy::load(policy_path);
  std::istringstream in(read_user_file(record, kLogFile));
  std::unique_ptr<DeployPipeline> pipe;
  long line_no = 0, compared = 0, mismatches = 0, stopped = 0;
  double max_diff = 0.0;
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream s(line);
    char kind = 0;
    s >> kind;
    const auto bad = [&] { return UserError(fmt::format("{}:{}: a malformed '{}' line", record, line_no, kind)); };
    if (kind == 'L') {  // the node's watchdog latency allowance, before the 'A' line
      s >> cfg.deploy.watchdog_latency_allowance_s;
      if (!s || pipe) throw bad();
      continue;
    }
    if (kind == 'A') {
      std::array<SE2, 2> w;
      for (SE2& p : w) s >> p.x >> p.y >> p.yaw;
      if (!s) throw bad();
      pipe = std::make_unique<DeployPipeline>(cfg, w);
      continue;
    }
    if (!pipe) throw UserError(fmt::format("{}:{}: no 'A' line first", record, line_no));
    if (kind == 'O') {
      int i;
      RobotEstimate e;
      s >> i >> e.stamp >> e.pose_in_odom.x >> e.pose_in_odom.y >> e.pose_in_odom.yaw >> e.twist_in_base.vx >>
          e.twist_in_base.vy >> e.twist_in_base.wz;
      if (!s) throw bad();
      pipe->set_robot(i, e);
    } else if (kind == 'S') {
      int i;
      double stamp;
      std::size_t n;
      s >> i >> stamp >> n;
      std::vector<HeightSample> scan(n);
      for (HeightSample& p : scan) s >> p.x >> p.y >> p.z;
      if (!s) throw bad();
      if (n == 0)
        throw UserError(fmt::format("{}:{}: a scan recorded without points (~record_points)", record, line_no));
      pipe->add_scan(i, stamp, scan);
    } else if (kind == 'M') {
      double stamp;
      std::size_t n;
      s >> stamp >> n;
      std::vector<float> z(n);
      for (float& h : z) s >> h;
      if (!s) throw bad();
      pipe->set_height_map(stamp, z);
    } else if (kind == 'W') {
      double stamp;
      std::size_t n;
      s >> stamp >> n;
      std::vector<Vec2> w(n);
      for (Vec2& p : w) s >> p.x() >> p.y();
      if (!s || n == 0) throw bad();
      pipe->set_waypoints(stamp, std::move(w));
    } else if (kind == 'J') {
      double stamp, f, l;
      s >> stamp >> f >> l;
      if (!s) throw bad();
      pipe->set_joystick(stamp, f, l);
    } else if (kind == 'D') {
      double now;
      int node_stopped;
      std::array<double, 6> c;
      s >> now >> node_stopped;
      for (double& v : c) s >> v;
      if (!s) throw bad();
      const DeployDecision d = pipe->decide(now, policy);
      pipe->take_age_log();
      double diff = 0.0;
      for (int i = 0; i < 2; ++i) {
        diff = std::max({diff, std::abs(d.cmd_in_base[i].vx - c[3 * i]), std::abs(d.cmd_in_base[i].vy - c[3 * i + 1]),
                         std::abs(d.cmd_in_base[i].wz - c[3 * i + 2])});
      }
      ++compared;
      stopped += d.stopped;
      max_diff = std::max(max_diff, diff);
      if (diff > tol || d.stopped != (node_stopped != 0)) {
        if (mismatches < 5)
          std::printf("%s:%ld: decision at %.6f differs by %.3g (stopped: node %d, in-process %d)\n", record.c_str(),
                      line_no, now, diff, node_stopped, d.stopped ? 1 : 0);
        ++mismatches;
      }
    } else if (kind != 0) {
      throw UserError(fmt::format("{}:{}: an unknown line kind '{}'", record, line_no, kind));
    }
  }
  std::printf("tandem_ros_replay: %ld decisions compared (%ld stopped), max |difference| %.3g, %ld mismatches\n",
              compared, stopped, max_diff, mismatches);
  return compared > 0 && mismatches == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) {
    std::fprintf(stderr, "usage: tandem_ros_replay CONFIG POLICY RECORD [TOLERANCE]\n");
    return 2;
  }
  try {
    return replay(argv[1], argv[2], argv[3], argc == 5 ? std::stod(argv[4]) : 1e-5);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tandem_ros_replay: %s\n", e.what());
    return 2;
  }
}
