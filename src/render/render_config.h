#pragma once
// Render section of the config (`tandem render`, ours): the video's default size and rate, its encoding, the
// tracking camera and the colours of what the renderer draws beside the MuJoCo model (boxes, waypoints, the
// object frame). The struct holds no defaults: configs/paper.yaml does; the reader below checks ranges.

namespace tandem {

class YamlMap;

/// What `tandem render` draws and how (configs/paper.yaml, section render).
struct RenderConfig {
  int width, height;                ///< default frame size [px]
  double fps;                       ///< default video frame rate [1/s]
  int crf;                          ///< libx264 constant rate factor (higher: smaller file, lower quality)
  double camera_distance;           ///< tracking camera's distance from the object frame [m]
  double camera_elevation_deg;      ///< its elevation (negative looks down) [deg]
  double camera_azimuth_deg;        ///< its azimuth in the world frame [deg]
  double camera_lookat_height;      ///< height of the point it looks at, above the object frame's xy [m]
  double camera_tau;                ///< time constant of the camera's low-pass follow of the object [s]
  double axis_length;               ///< length of the drawn object frame axes [m]
  double waypoint_height;           ///< height of a waypoint's marker post [m]
  double box_rgba[4];               ///< obstacle colour
  double waypoint_rgba[4];          ///< colour of a waypoint still to reach
  double reached_waypoint_rgba[4];  ///< colour of a waypoint passed
};

/// Reads the render section; a problem is a UserError naming file, line and key.
RenderConfig read_render(const YamlMap& m);

}  // namespace tandem
