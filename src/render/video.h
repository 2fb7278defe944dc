#pragma once
// A replay rendered into a video file: frames from ReplayRenderer piped as raw RGB into Debian's `ffmpeg`
// (libx264 where the build has it, else MPEG-4 part 2), written through a temporary file renamed at the end.
#include <string>

#include "render/render_config.h"
#include "render/replay.h"

namespace tandem {

/// The size, rate and length of one video; `seconds` <= 0 renders the whole replay.
struct VideoSettings {
  int width, height;
  double fps;
  double seconds;
  bool progress;  ///< print a progress line with the ETA to stderr
};

/// What render_video made and how long it took.
struct RenderStats {
  int frames;
  double video_s;            ///< length of the video [s]
  double wall_s;             ///< wall time of set-up, rendering and encoding [s]
  double ms_per_frame;       ///< wall time per frame, rendering and piping [ms]
  double draw_ms_per_frame;  ///< of which MuJoCo's render and pixel read-back [ms]
  long bytes;                ///< size of the written file
  std::string codec, device;
};

/// The video encoder Debian's ffmpeg on PATH offers ("libx264" or "mpeg4"); a UserError when ffmpeg is not on
/// PATH or has neither.
std::string find_video_codec();

/// Checks `video` and `out` before any work: the size and rate within range, a known extension, an existing
/// directory, ffmpeg on PATH; a UserError names the problem. Returns the codec (find_video_codec).
std::string check_video_request(const VideoSettings& video, const std::string& out);

/// Renders `replay` per `video` into `out` (.mp4, .mkv, .mov or .avi). Bad settings, a missing ffmpeg or EGL,
/// or a failed encode are UserErrors naming the cause.
RenderStats render_video(const Replay& replay, const RenderConfig& cfg, const VideoSettings& video,
                         const std::string& out);

}  // namespace tandem
