#pragma once
// Render section of the config (`tandem render`, ours): the video's default size and rate, its encoding, the
// tracking camera and the colours of what the renderer draws beside the MuJoCo model (boxes, waypoints, the
// object frame). Each key is declared once, below (core/config_fields.h); configs/paper.yaml holds every value.
#include <vector>

#include "core/config_fields.h"

namespace tandem {

class YamlMap;

// clang-format off
/// The keys of the `render` section, one line each (core/config_fields.h).
#define TANDEM_RENDER_KEYS(X) \
  X(integer, width, Bound::closed(16, 3840), "default frame width [px] (--width)") \
  X(integer, height, Bound::closed(16, 2160), "default frame height [px] (--height)") \
  X(number, fps, Bound::closed(1.0, 240.0), "default video frame rate [1/s]") \
  X(integer, crf, Bound::closed(0, 51), "libx264 constant rate factor (higher: smaller file, lower quality)") \
  X(number, camera_distance, Bound::closed(0.5, 100.0), "tracking camera's distance from the object frame [m]") \
  X(number, camera_elevation_deg, Bound::closed(-90.0, 90.0), "its elevation (negative looks down) [deg]") \
  X(number, camera_azimuth_deg, Bound::closed(-360.0, 360.0), "its azimuth in the world frame [deg]") \
  X(number, camera_lookat_height, Bound::closed(0.0, 10.0), "height of the point it looks at, above the object frame's xy [m]") \
  X(number, camera_tau, Bound::closed(0.0, 10.0), "time constant of the camera's low-pass follow of the object [s]") \
  X(number, axis_length, Bound::closed(0.0, 5.0), "length of the drawn object frame axes [m]") \
  X(number, waypoint_height, Bound::closed(0.0, 5.0), "height of a waypoint's marker post [m]") \
  X(array, box_rgba, 4, Bound::closed(0.0, 1.0), "obstacle colour") \
  X(array, waypoint_rgba, 4, Bound::closed(0.0, 1.0), "colour of a waypoint still to reach") \
  X(array, reached_waypoint_rgba, 4, Bound::closed(0.0, 1.0), "colour of a waypoint passed")
// clang-format on

/// What `tandem render` draws and how (configs/paper.yaml, section render).
struct RenderConfig {
  TANDEM_RENDER_KEYS(TANDEM_CONFIG_MEMBER)
};

/// Reads the render section; a problem is a UserError naming file, line and key.
RenderConfig read_render(const YamlMap& m);
/// The `render` keys, for `tandem check --keys`.
std::vector<ConfigKeyDoc> render_keys();

}  // namespace tandem
