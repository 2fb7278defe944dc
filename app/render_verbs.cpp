#include "render_verbs.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "config/config.h"
#include "core/text.h"
#include "env/episode_source.h"
#include "env/rollout.h"
#include "render/replay.h"
#include "render/video.h"
#include "scenarios/scenario.h"

namespace tandem::cli {
namespace {

struct RenderFlags {
  std::string scenario, replay, out, json_out;
  std::string method = "scripted", policy;
  std::uint64_t seed = 0;
  double seconds = 0.0, fps = 0.0;
  int width = 0, height = 0;
};

int run_render(const std::string& config_path, const RenderFlags& f) {
  if (f.scenario.empty() == f.replay.empty())
    throw UserError("render needs exactly one of --scenario FILE (run a rollout) and --replay DIR (a recorded one)");
  const Config cfg = load_cli_config(config_path);
  const VideoSettings video{f.width > 0 ? f.width : cfg.render.width, f.height > 0 ? f.height : cfg.render.height,
                            f.fps > 0.0 ? f.fps : cfg.render.fps, f.seconds, true};
  check_video_request(video, f.out);  // a bad --out or a missing ffmpeg fails before the rollout runs
  Replay replay;
  double rollout_wall = 0.0;
  if (!f.replay.empty()) {
    replay = read_replay(f.replay);
  } else {
    Scenario sc = load_scenario(f.scenario);
    if (f.seconds > 0.0) sc.duration_s = f.seconds;
    auto source = std::make_shared<const ScenarioSource>(cfg, sc);
    const double L = source->bar_length() > 0.0 ? source->bar_length() : cfg.system.L;
    const LoadedPolicy policy = load_policy(cfg, f.method, f.policy, L);
    std::fprintf(stderr, "render: rollout of %s on '%s' for up to %.0f s (seed %llu)...\n", f.method.c_str(),
                 sc.name.c_str(), sc.duration_s, static_cast<unsigned long long>(f.seed));
    const auto t0 = std::chrono::steady_clock::now();
    const RolloutResult r = rollout_with(cfg, source, policy, f.seed);
    rollout_wall = since(t0);
    std::fprintf(stderr, "render: rollout ended (%s) after %.2f s simulated, %.1f s wall\n",
                 r.success ? "goal" : end_reason_name(r.reason), r.time_s, rollout_wall);
    replay = make_replay(cfg, *source, sc.waypoints, r, sc.name, f.method);
  }
  const RenderStats s = render_video(replay, cfg.render, video, f.out);
  const double total = s.wall_s + rollout_wall;
  FILE* human = f.json_out == "-" ? stderr : stdout;
  std::fprintf(human, "rendered '%s' (%s): %d frames of %dx%d at %.0f fps (%.1f s of video), %s, %.1f MB\n",
               replay.scenario.c_str(), replay.method.c_str(), s.frames, video.width, video.height, video.fps,
               s.video_s, s.codec.c_str(), s.bytes / 1e6);
  std::fprintf(human, "  %.1f ms per frame (%.1f ms MuJoCo render + read-back), %.1f s wall (%.1f s rollout); %s\n",
               s.ms_per_frame, s.draw_ms_per_frame, total, rollout_wall, s.device.c_str());
  std::fprintf(human, "wrote %s\n", f.out.c_str());
  const nlohmann::json j = {{"out", f.out},
                            {"scenario", replay.scenario},
                            {"method", replay.method},
                            {"frames", s.frames},
                            {"width", video.width},
                            {"height", video.height},
                            {"fps", video.fps},
                            {"video_s", s.video_s},
                            {"codec", s.codec},
                            {"bytes", s.bytes},
                            {"ms_per_frame", s.ms_per_frame},
                            {"draw_ms_per_frame", s.draw_ms_per_frame},
                            {"render_wall_s", s.wall_s},
                            {"rollout_wall_s", rollout_wall},
                            {"wall_s", total},
                            {"device", s.device}};
  emit_json(json_text(j, 1), f.json_out);
  return 0;
}

}  // namespace

void add_render_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs) {
  auto* render = app.add_subcommand("render", "render a rollout (run now or recorded) into a video with MuJoCo");
  auto f = std::make_shared<RenderFlags>();
  render->add_option("--scenario", f->scenario, "scenario file: run a rollout on it and render it")
      ->transform(input_file());
  render->add_option("--replay", f->replay, "directory of a recorded `tandem rollout` (replay.json, world.xml)");
  render->add_option("--method", f->method, "with --scenario: scripted, ppo or mappo")
      ->check(CLI::IsMember({"ppo", "mappo", "scripted"}));
  render->add_option("--policy", f->policy, "checkpoint (.pt) for --method ppo or mappo")->transform(input_file());
  render->add_option("--seed", f->seed, "with --scenario: trial seed (start jitter, noise)")->check(seed_range());
  render->add_option("--seconds", f->seconds, "render at most this many seconds (--scenario: simulate as long)")
      ->check(above(0, kMaxScenarioDuration));
  render->add_option("--width", f->width, "frame width, px (default render.width)")->check(in_range(16, 3840));
  render->add_option("--height", f->height, "frame height, px (default render.height)")->check(in_range(16, 2160));
  render->add_option("--fps", f->fps, "frames per second (default render.fps)")->check(in_range(1, 240));
  render->add_option("--out", f->out, "video file (.mp4, .mkv, .mov or .avi)")->required();
  add_json_option(render, f->json_out);
  verbs.add(render, [&inv, f] { return run_render(inv.config, *f); });
}

}  // namespace tandem::cli
