#include "render/render_config.h"

#include "core/yaml_reader.h"

namespace tandem {

RenderConfig read_render(const YamlMap& m) {
  RenderConfig c;
  c.width = m.integer("width", Bound::closed(16, 3840));
  c.height = m.integer("height", Bound::closed(16, 2160));
  c.fps = m.number("fps", Bound::closed(1.0, 240.0));
  c.crf = m.integer("crf", Bound::closed(0, 51));
  c.camera_distance = m.number("camera_distance", Bound::closed(0.5, 100.0));
  c.camera_elevation_deg = m.number("camera_elevation_deg", Bound::closed(-90.0, 90.0));
  c.camera_azimuth_deg = m.number("camera_azimuth_deg", Bound::closed(-360.0, 360.0));
  c.camera_lookat_height = m.number("camera_lookat_height", Bound::closed(0.0, 10.0));
  c.camera_tau = m.number("camera_tau", Bound::closed(0.0, 10.0));
  c.axis_length = m.number("axis_length", Bound::closed(0.0, 5.0));
  c.waypoint_height = m.number("waypoint_height", Bound::closed(0.0, 5.0));
  read_array(m, "box_rgba", c.box_rgba, Bound::closed(0.0, 1.0));
  read_array(m, "waypoint_rgba", c.waypoint_rgba, Bound::closed(0.0, 1.0));
  read_array(m, "reached_waypoint_rgba", c.reached_waypoint_rgba, Bound::closed(0.0, 1.0));
  m.finish();
  return c;
}

}  // namespace tandem
