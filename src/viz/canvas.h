#pragma once
// Internal drawing surface of the figures: a cairo PNG or SVG surface chosen by the file extension, a world
// to pixel transform with y up and equal aspect (a FigureLayout), and the furniture of a plot: frame, metre
// ticks, title, legend. Drawing calls take world points (Vec2) or pixel coordinates (u right, v down).
#include <cairo.h>

#include <string>
#include <vector>

#include "core/geometry.h"
#include "terrain/terrain.h"
#include "viz/figures.h"

namespace tandem {

/// An opaque colour, components in [0, 1].
struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;
};

/// A colour from 0xRRGGBB.
constexpr Rgb rgb_hex(unsigned hex) {
  return {((hex >> 16) & 0xff) / 255.0, ((hex >> 8) & 0xff) / 255.0, (hex & 0xff) / 255.0};
}

/// Linear blend of two colours, `f` in [0, 1] from `a` to `b`.
Rgb mix(const Rgb& a, const Rgb& b, double f);

/// Free space around the plot area [px].
struct Margins {
  double left = 0.0, right = 0.0, top = 0.0, bottom = 0.0;
};

/// Fits `world` into at most max_plot_width x max_plot_height pixels with equal aspect, plus margins.
FigureLayout fit_layout(const Rect& world, double max_plot_width, double max_plot_height, const Margins& margins);

/// The four corners of a box footprint in world, counter-clockwise.
std::vector<Vec2> box_corners(const Box& box);
/// The corners of a relief slab's top face seen from above, in world xy.
std::vector<Vec2> slab_corners(const Slab& slab);

/// Horizontal and vertical anchoring of a text at its point.
enum class HAlign { left, centre, right };
enum class VAlign { top, middle, baseline };

/// One legend row: a glyph in `colour` and a label.
struct LegendEntry {
  enum class Glyph { line, dashed_outline, patch, star, dot };
  Glyph glyph = Glyph::line;
  Rgb colour;
  std::string label;
};

/// Width and height [px] a legend of `entries` takes (measured with the canvas's font).
Vec2 legend_size(const std::vector<LegendEntry>& entries);

/// A cairo surface for one figure. Construct, draw, then finish() to write the file.
class Canvas {
 public:
  /// Opens a PNG (.png) or SVG (.svg) surface in memory for `path`; any other extension is a UserError naming the
  /// path. Nothing is written before finish().
  Canvas(const std::string& path, const FigureLayout& layout);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  /// Moves the world-to-pixel transform and the plot area to `layout` (a panel of a multi-panel figure); the
  /// image keeps the size it was opened with.
  void set_layout(const FigureLayout& layout) {
    clip_to_plot(false);
    layout_ = layout;
  }
  /// Pixel coordinates of a world point.
  Vec2 px(const Vec2& world) const { return layout_.to_pixel(world); }
  const FigureLayout& layout() const { return layout_; }
  /// The plot area in pixels: left, top, right, bottom.
  double plot_left() const { return px({layout_.world.min_x, 0.0}).x(); }
  double plot_right() const { return px({layout_.world.max_x, 0.0}).x(); }
  double plot_top() const { return px({0.0, layout_.world.max_y}).y(); }
  double plot_bottom() const { return px({0.0, layout_.world.min_y}).y(); }

  /// Restricts drawing to the plot area (true) or lifts the restriction (false).
  void clip_to_plot(bool on);

  /// Fills a world polygon with `fill` at opacity `alpha`; strokes it with `stroke` when stroke_px > 0.
  void polygon(const std::vector<Vec2>& world, const Rgb& fill, double alpha, const Rgb& stroke, double stroke_px);
  /// Strokes a world polygon's outline only, optionally dashed.
  void outline(const std::vector<Vec2>& world, const Rgb& colour, double width_px, bool dashed);
  /// Strokes a world polyline.
  void polyline(const std::vector<Vec2>& world, const Rgb& colour, double width_px, double alpha = 1.0);
  /// A filled dot of radius_px at a world point, outlined when outline_px > 0.
  void dot(const Vec2& world, double radius_px, const Rgb& fill, const Rgb& outline, double outline_px);
  /// A five-pointed star of outer radius radius_px at a world point.
  void star(const Vec2& world, double radius_px, const Rgb& fill, const Rgb& outline);
  /// A line from a to b (world) with an arrow head at b.
  void arrow(const Vec2& a, const Vec2& b, const Rgb& colour, double width_px);

  /// Filled rectangle in pixel coordinates.
  void pixel_rect(double u, double v, double w, double h, const Rgb& fill, double alpha = 1.0);
  /// Line in pixel coordinates.
  void pixel_line(double u0, double v0, double u1, double v1, const Rgb& colour, double width_px);
  /// Text at pixel (u, v), anchored by h and v, rotated by `angle` radians (counter-clockwise on screen).
  void text(double u, double v, const std::string& s, double size, HAlign h, VAlign va, const Rgb& colour,
            bool bold = false, double angle = 0.0);

  /// Frame around the plot area, metre ticks with labels on the bottom (x) and left (y) sides, and axis
  /// names. x tick labels sit `x_label_offset_px` below the frame.
  void axes(double x_label_offset_px);
  /// Bold title centred above the plot area, `v` pixels from the top of the image.
  void title(const std::string& s, double v);
  /// A framed legend whose top-left corner is at pixel (u, v).
  void legend(double u, double v, const std::vector<LegendEntry>& entries);

  /// Writes the file with core/io.h's write_file_atomic; a cairo failure or a failed write is a UserError
  /// "cannot write '<path>': <cairo status or strerror>".
  void finish();

 private:
  void path_polygon(const std::vector<Vec2>& world);
  void set(const Rgb& c, double alpha = 1.0);
  void check(cairo_status_t status) const;

  std::string path_;
  bool svg_ = false;
  std::string svg_bytes_;  ///< the SVG surface's output so far
  FigureLayout layout_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
  bool clipped_ = false;
};

}  // namespace tandem
