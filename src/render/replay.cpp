#include "render/replay.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/io.h"
#include "core/text.h"
#include "sim/world.h"

namespace tandem {

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

/// Replay file format version, checked when reading.
constexpr int kReplayFormat = 1;

json box_json(const Box& b) { return {b.x, b.y, b.size_x, b.size_y, b.height, b.yaw}; }

Box box_from(const json& j) {
  if (!j.is_array() || j.size() != 6) throw std::runtime_error("a box is [x, y, size_x, size_y, height, yaw]");
  Box b;
  b.x = j[0].get<double>();
  b.y = j[1].get<double>();
  b.size_x = j[2].get<double>();
  b.size_y = j[3].get<double>();
  b.height = j[4].get<double>();
  b.yaw = j[5].get<double>();
  return b;
}

std::vector<Box> boxes_from(const json& j) {
  std::vector<Box> out;
  for (const json& b : j) out.push_back(box_from(b));
  return out;
}

/// Normalised lerp of the quaternion at qpos[adr..adr+3] toward b's (same hemisphere).
void nlerp_quat(const double* a, const double* b, double s, double* out) {
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const double sign = dot < 0.0 ? -1.0 : 1.0;
  double n = 0.0;
  for (int k = 0; k < 4; ++k) {
    out[k] = (1.0 - s) * a[k] + s * sign * b[k];
    n += out[k] * out[k];
  }
  n = std::sqrt(n);
  if (n > 0.0)
    for (int k = 0; k < 4; ++k) out[k] /= n;
}

/// Largest mjData stack a replayed world may ask for, in numbers (8 bytes each): 1 GiB, far above the worlds
/// tandem records (a few MiB), so that a hand-edited <size nstack> cannot make the renderer's allocation fail.
constexpr long kMaxReplayStack = 1L << 27;

/// The first attribute of the XML text `xml` that names a file or a directory in MJCF (file, fileup, ...,
/// meshdir, texturedir, assetdir), or "" when there is none.
std::string file_attribute(const std::string& xml) {
  const auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::size_t i = 0; i < xml.size();) {
    if (!word(xml[i]) || (i > 0 && word(xml[i - 1]))) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < xml.size() && word(xml[end])) ++end;
    std::string name = xml.substr(i, end - i);
    std::size_t next = end;
    while (next < xml.size() && std::isspace(static_cast<unsigned char>(xml[next]))) ++next;
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
    if (next < xml.size() && xml[next] == '=' &&
        (name.rfind("file", 0) == 0 || name == "meshdir" || name == "texturedir" || name == "assetdir"))
      return name;
    i = end;
  }
  return "";
}

/// Checks the world.xml of a replay (read from `path`) as a user's file: it names no other file (tandem's worlds
/// embed everything; a file attribute could point at a FIFO or a device), compiles, fits the stack bound and has
/// the replay's qpos size. Any failure is a UserError naming the file.
void check_replay_world(const Replay& r, const std::string& path) {
  if (const std::string name = file_attribute(r.world_mjcf); !name.empty())
    throw UserError(
        fmt::format("'{}' is not a tandem world: its attribute '{}' names a file (a recorded world "
                    "embeds everything it needs)",
                    path, name));
  std::string error;
  const auto model = try_compile_mjcf_model(r.world_mjcf, error);
  while (!error.empty() && std::isspace(static_cast<unsigned char>(error.back()))) error.pop_back();
  if (!model) throw UserError(fmt::format("'{}' does not compile as MuJoCo XML: {}", path, printable(error)));
  if (model->nstack > kMaxReplayStack)
    throw UserError(fmt::format("'{}' asks for a {}-number mjData stack, more than the {} allowed", path, model->nstack,
                                kMaxReplayStack));
  if (static_cast<int>(r.samples[0].qpos.size()) != model->nq)
    throw UserError(fmt::format("the replay's qpos holds {} numbers, its world '{}' model {}", r.samples[0].qpos.size(),
                                path, model->nq));
}

}  // namespace

Replay make_replay(const Config& cfg, const EpisodeSource& source, const std::vector<Vec2>& waypoints,
                   const RolloutResult& r, const std::string& scenario, const std::string& method) {
  Replay out;
  out.scenario = scenario;
  out.method = method;
  out.world_mjcf = build_world_mjcf(source.world_spec(cfg));
  out.bar_height = cfg.system.bar_height;
  out.R_wp = cfg.paths.R_wp;
  out.boxes = source.terrain().boxes;
  out.waypoints = waypoints;
  for (const RolloutSample& s : r.samples) {
    TANDEM_CHECK(!s.qpos.empty(), "a replay needs a rollout recorded with its state");
    ReplaySample rs{s.t, s.object, s.next_waypoint, s.qpos, {}};
    for (const MovingBox& mb : source.moving_obstacles()) rs.moving.push_back(mb.at(s.t));
    out.samples.push_back(std::move(rs));
  }
  return out;
}

void write_replay(const std::string& dir, const Replay& replay) {
  json boxes = json::array(), waypoints = json::array(), samples = json::array();
  for (const Box& b : replay.boxes) boxes.push_back(box_json(b));
  for (const Vec2& w : replay.waypoints) waypoints.push_back({w.x(), w.y()});
  for (const ReplaySample& s : replay.samples) {
    json moving = json::array();
    for (const Box& b : s.moving) moving.push_back(box_json(b));
    samples.push_back({{"t", s.t},
                       {"object", {s.object.x, s.object.y, s.object.yaw}},
                       {"next_waypoint", s.next_waypoint},
                       {"qpos", s.qpos},
                       {"moving", moving}});
  }
  const json j = {{"format", kReplayFormat}, {"scenario", replay.scenario},     {"method", replay.method},
                  {"world", "world.xml"},    {"bar_height", replay.bar_height}, {"R_wp", replay.R_wp},
                  {"boxes", boxes},          {"waypoints", waypoints},          {"samples", samples}};
  write_file_atomic((fs::path(dir) / "world.xml").string(), replay.world_mjcf);
  write_file_atomic((fs::path(dir) / "replay.json").string(), json_text(j) + "\n");
}

Replay read_replay(const std::string& dir) {
  const PathKind kind = path_kind(dir, "--replay");
  if (kind == PathKind::kOther)
    throw UserError(
        fmt::format("--replay '{}' is not a directory (record one with `tandem rollout --out {}`)", dir, dir));
  const std::string path = (fs::path(dir) / "replay.json").string();
  if (kind == PathKind::kMissing || path_kind(path, "--replay") == PathKind::kMissing)
    throw UserError(fmt::format("'{}' holds no replay.json (record one with `tandem rollout --out {}`)", dir, dir));
  const std::string text = read_user_file(path, kReplayFile);
  Replay r;
  std::string world_path;
  try {
    const json j = json::parse(text);
    if (j.at("format").get<int>() != kReplayFormat)
      throw std::runtime_error(
          fmt::format("format {} is not the supported {}", j.at("format").get<int>(), kReplayFormat));
    r.scenario = j.at("scenario").get<std::string>();
    r.method = j.at("method").get<std::string>();
    world_path = (fs::path(dir) / j.at("world").get<std::string>()).string();
    r.world_mjcf = read_user_file(world_path, kMjcfFile);
    r.bar_height = j.at("bar_height").get<double>();
    r.R_wp = j.at("R_wp").get<double>();
    r.boxes = boxes_from(j.at("boxes"));
    for (const json& w : j.at("waypoints")) r.waypoints.emplace_back(w.at(0).get<double>(), w.at(1).get<double>());
    double t_prev = -1.0;
    for (const json& s : j.at("samples")) {
      ReplaySample rs;
      rs.t = s.at("t").get<double>();
      if (!(rs.t > t_prev) || !std::isfinite(rs.t)) throw std::runtime_error("sample times must increase");
      t_prev = rs.t;
      const json& o = s.at("object");
      rs.object = SE2{o.at(0).get<double>(), o.at(1).get<double>(), o.at(2).get<double>()};
      rs.next_waypoint = s.at("next_waypoint").get<int>();
      rs.qpos = s.at("qpos").get<std::vector<double>>();
      rs.moving = boxes_from(s.at("moving"));
      if (!r.samples.empty() && rs.qpos.size() != r.samples[0].qpos.size())
        throw std::runtime_error("samples hold qpos of different lengths");
      r.samples.push_back(std::move(rs));
    }
    if (r.samples.empty()) throw std::runtime_error("no samples");
  } catch (const UserError&) {
    throw;
  } catch (const std::exception& e) {
    throw UserError(fmt::format("'{}' is not a tandem replay: {}", path, e.what()));
  }
  check_replay_world(r, world_path);
  return r;
}

int replay_state_at(const Replay& replay, const mjModel* m, double t, double* qpos, SE2* object) {
  const auto& S = replay.samples;
  TANDEM_CHECK(!S.empty(), "empty replay");
  TANDEM_CHECK(static_cast<int>(S[0].qpos.size()) == m->nq, "replay qpos does not fit the model");
  t = std::clamp(t, S.front().t, S.back().t);
  const int n = static_cast<int>(S.size());
  const auto it = std::upper_bound(S.begin(), S.end(), t, [](double v, const ReplaySample& s) { return v < s.t; });
  const int k1 = std::min(static_cast<int>(it - S.begin()), n - 1);
  const int k0 = std::max(k1 - 1, 0);
  const ReplaySample &a = S[k0], &b = S[k1];
  const double s = b.t > a.t ? std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0) : 0.0;
  for (int i = 0; i < m->nq; ++i) qpos[i] = (1.0 - s) * a.qpos[i] + s * b.qpos[i];
  for (int j = 0; j < m->njnt; ++j) {
    const int adr = m->jnt_qposadr[j];
    if (m->jnt_type[j] == mjJNT_FREE) nlerp_quat(&a.qpos[adr + 3], &b.qpos[adr + 3], s, qpos + adr + 3);
    if (m->jnt_type[j] == mjJNT_BALL) nlerp_quat(&a.qpos[adr], &b.qpos[adr], s, qpos + adr);
  }
  const double dyaw = wrap_angle(b.object.yaw - a.object.yaw);
  *object =
      SE2{(1.0 - s) * a.object.x + s * b.object.x, (1.0 - s) * a.object.y + s * b.object.y, a.object.yaw + s * dyaw};
  return s < 1.0 ? k0 : k1;
}

}  // namespace tandem
