#include "render/video.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "core/error.h"
#include "core/io.h"
#include "render/renderer.h"

namespace tandem {

namespace {

namespace fs = std::filesystem;

/// The path of `name` on PATH, or empty.
std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string candidate = (fs::path(dirs.substr(start, end - start)) / name).string();
    if (end > start && access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return {};
}

/// `s` quoted for /bin/sh.
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// The whole standard output of a shell command (its exit status ignored).
std::string command_output(const std::string& command) {
  FILE* p = popen(command.c_str(), "r");
  if (!p) return {};
  std::string out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
  pclose(p);
  return out;
}

/// Ignores SIGPIPE while it lives (a dying ffmpeg then fails our write instead of killing us).
class IgnoreSigpipe {
 public:
  IgnoreSigpipe() : old_(std::signal(SIGPIPE, SIG_IGN)) {}
  ~IgnoreSigpipe() { std::signal(SIGPIPE, old_); }

 private:
  void (*old_)(int);
};

/// Prints "render: frame k/N (p%), x ms/frame, ETA s" to stderr, at most twice a second.
class Progress {
 public:
  explicit Progress(int frames) : frames_(frames), t0_(std::chrono::steady_clock::now()), last_(t0_) {}
  void update(int done) {
    const auto now = std::chrono::steady_clock::now();
    if (done < frames_ && now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - t0_).count();
    const double per = done > 0 ? elapsed / done : 0.0;
    std::fprintf(stderr, "%srender: frame %d/%d (%.0f%%), %.1f ms/frame, ETA %.0f s%s", tty_ ? "\r" : "", done, frames_,
                 100.0 * done / frames_, 1e3 * per, per * (frames_ - done),
                 tty_ ? (done == frames_ ? "\n" : "") : "\n");
    std::fflush(stderr);
  }

 private:
  int frames_;
  std::chrono::steady_clock::time_point t0_, last_;
  bool tty_ = isatty(STDERR_FILENO) != 0;
};

}  // namespace

std::string find_video_codec() {
  const std::string ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty())
    throw UserError("cannot render: ffmpeg is not on PATH (Debian: apt-get install ffmpeg, see scripts/setup.sh)");
  const std::string encoders = command_output(shell_quote(ffmpeg) + " -hide_banner -encoders 2>/dev/null");
  if (encoders.find(" libx264 ") != std::string::npos) return "libx264";
  if (encoders.find(" mpeg4 ") != std::string::npos) return "mpeg4";
  throw UserError(fmt::format("cannot render: {} has neither the libx264 nor the mpeg4 encoder", ffmpeg));
}

std::string check_video_request(const VideoSettings& video, const std::string& out) {
  const fs::path out_path(out);
  const std::string ext = out_path.extension().string();
  if (ext != ".mp4" && ext != ".mkv" && ext != ".mov" && ext != ".avi")
    throw UserError(fmt::format("--out '{}': the video must end in .mp4, .mkv, .mov or .avi", out));
  if (!(video.fps >= 1.0 && video.fps <= 240.0))
    throw UserError(fmt::format("frame rate {} is outside [1, 240] per second", video.fps));
  if (video.width < 16 || video.height < 16 || video.width > 3840 || video.height > 2160)
    throw UserError(fmt::format("frame size {}x{} is outside 16x16 .. 3840x2160", video.width, video.height));
  const fs::path dir = out_path.parent_path().empty() ? fs::path(".") : out_path.parent_path();
  if (path_kind(dir.string(), "--out") != PathKind::kDirectory)
    throw UserError(fmt::format("--out '{}': no directory '{}'", out, dir.string()));
  return find_video_codec();
}

RenderStats render_video(const Replay& replay, const RenderConfig& cfg, const VideoSettings& video,
                         const std::string& out) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string codec = check_video_request(video, out);
  const fs::path out_path(out);
  const std::string ext = out_path.extension().string();
  const fs::path dir = out_path.parent_path().empty() ? fs::path(".") : out_path.parent_path();
  const double length = video.seconds > 0.0 ? std::min(video.seconds, replay.duration()) : replay.duration();
  const int frames = std::max(1, static_cast<int>(std::ceil(length * video.fps - 1e-9)));

  ReplayRenderer renderer(replay, cfg, video.width, video.height);
  const fs::path tmp = dir / (out_path.stem().string() + ".part" + ext);
  // Rows come bottom-up from OpenGL: vflip; libx264's yuv420p needs even sides: pad by one pixel if need be.
  const std::string quality = codec == "libx264" ? fmt::format("-preset veryfast -crf {}", cfg.crf) : "-q:v 5";
  const std::string command = fmt::format(
      "{} -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s {}x{} -r {} -i - "
      "-vf 'vflip,pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v {} {} -pix_fmt yuv420p -movflags +faststart {}",
      shell_quote(find_on_path("ffmpeg")), video.width, video.height, video.fps, codec, quality,
      shell_quote(tmp.string()));
  IgnoreSigpipe ignore_sigpipe;
  FILE* pipe = popen(command.c_str(), "w");
  if (!pipe) throw UserError(fmt::format("cannot render: cannot start ffmpeg ({})", command));
  std::vector<unsigned char> rgb(static_cast<std::size_t>(video.width) * video.height * 3);
  Progress progress(frames);
  double draw_s = 0.0;
  bool write_failed = false;
  const auto t_frames = std::chrono::steady_clock::now();
  for (int k = 0; k < frames && !write_failed; ++k) {
    const auto t_draw = std::chrono::steady_clock::now();
    renderer.draw(k / video.fps, k == 0 ? 0.0 : 1.0 / video.fps, rgb.data());
    draw_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_draw).count();
    write_failed = std::fwrite(rgb.data(), 1, rgb.size(), pipe) != rgb.size();
    if (video.progress) progress.update(k + 1);
  }
  const double frames_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_frames).count();
  const int status = pclose(pipe);
  std::error_code ec;
  if (write_failed || status != 0 || !fs::exists(tmp, ec)) {
    fs::remove(tmp, ec);
    throw UserError(fmt::format("cannot render '{}': ffmpeg failed (exit status {}{})", out,
                                WIFEXITED(status) ? WEXITSTATUS(status) : -1,
                                write_failed ? ", it stopped reading frames" : ""));
  }
  fs::rename(tmp, out_path, ec);
  if (ec) throw UserError(fmt::format("cannot write '{}': {}", out, ec.message()));
  RenderStats s;
  s.frames = frames;
  s.video_s = frames / video.fps;
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.ms_per_frame = 1e3 * frames_s / frames;
  s.draw_ms_per_frame = 1e3 * draw_s / frames;
  const std::uintmax_t bytes = fs::file_size(out_path, ec);
  s.bytes = ec ? 0L : static_cast<long>(bytes);
  s.codec = codec;
  s.device = renderer.device();
  return s;
}

}  // namespace tandem
