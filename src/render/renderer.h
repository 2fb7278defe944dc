#pragma once
// Frames of a replay from MuJoCo's own renderer (mjv_* scene, mjr_* OpenGL), offscreen in a headless EGL context:
// the world model (both fidelities) posed by the replay's qpos, plus decor geoms for the boxes, the waypoints and
// the object frame's axes, seen by a camera that tracks the object.
#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "core/geometry.h"
#include "render/egl_context.h"
#include "render/render_config.h"
#include "render/replay.h"

namespace tandem {

/// Renders a replay's frames at a fixed size. One per thread (it owns the thread's current GL context).
class ReplayRenderer {
 public:
  /// Sets up EGL, a copy of the replay's world (box slots hidden, its extent and centre the scene's rather than
  /// the parked slots') and MuJoCo's scene and context; a UserError when EGL cannot initialise.
  ReplayRenderer(const Replay& replay, const RenderConfig& cfg, int width, int height);
  ~ReplayRenderer();
  ReplayRenderer(const ReplayRenderer&) = delete;
  ReplayRenderer& operator=(const ReplayRenderer&) = delete;

  /// Draws the frame at episode time `t` into `rgb` (width x height x 3 bytes, rows bottom-up as OpenGL reads
  /// them). The camera follows the object through a low-pass of time constant camera_tau, advanced by `dt` [s]
  /// since the previous call (the first call starts it on the object).
  void draw(double t, double dt, unsigned char* rgb);
  int width() const { return width_; }
  int height() const { return height_; }
  /// The GL device, as EglContext::description().
  const std::string& device() const { return egl_.description(); }
  /// The model the frames pose (the replay's world).
  const mjModel* model() const { return m_; }

 private:
  void add_decor(const SE2& object, int sample);

  const Replay& replay_;
  RenderConfig cfg_;
  int width_, height_;
  EglContext egl_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  mjvScene scn_;
  mjvCamera cam_;
  mjvOption opt_;
  mjrContext con_;
  bool camera_started_ = false;
  Vec2 lookat_ = Vec2::Zero();
};

}  // namespace tandem
