#include "viz/canvas.h"

#include <cairo-svg.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "core/error.h"
#include "core/io.h"

namespace tandem {
namespace {

constexpr Rgb kBackground{1.0, 1.0, 1.0};
constexpr Rgb kInk{0.1, 0.1, 0.1};
constexpr Rgb kFrame{0.25, 0.25, 0.25};
constexpr Rgb kLegendFrame{0.6, 0.6, 0.6};
constexpr const char* kFontFamily = "sans-serif";
constexpr double kFrameWidthPx = 1.0;
constexpr double kTickLengthPx = 5.0;
constexpr double kTickLabelSize = 12.0;
constexpr double kAxisNameSize = 13.0;
constexpr double kTitleSize = 18.0;
constexpr double kMinTickSpacingPx = 70.0;
constexpr double kLegendTextSize = 13.0;
constexpr double kLegendRowPx = 22.0;
constexpr double kLegendGlyphPx = 28.0;
constexpr double kLegendPadPx = 8.0;
constexpr double kDashOnPx = 6.0, kDashOffPx = 4.0;
constexpr double kArrowHeadPx = 10.0;
constexpr double kStarInnerRatio = 0.4;

/// Smallest 1, 2 or 5 times a power of ten that is at least `raw`.
double nice_step(double raw) {
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

/// A tick label: as many decimals as the step needs.
std::string tick_label(double value, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(value) < 0.5 * step * 1e-6 ? 0.0 : value);
  return buf;
}

/// A cairo write function appending to the std::string `closure`.
cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

Rgb mix(const Rgb& a, const Rgb& b, double f) {
  f = std::clamp(f, 0.0, 1.0);
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

FigureLayout fit_layout(const Rect& world_in, double max_plot_width, double max_plot_height, const Margins& margins) {
  Rect world = world_in;
  constexpr double kMinSide = 1.0;
  if (world.width() < kMinSide) {
    const double c = 0.5 * (world.min_x + world.max_x);
    world.min_x = c - 0.5 * kMinSide, world.max_x = c + 0.5 * kMinSide;
  }
  if (world.height() < kMinSide) {
    const double c = 0.5 * (world.min_y + world.max_y);
    world.min_y = c - 0.5 * kMinSide, world.max_y = c + 0.5 * kMinSide;
  }
  FigureLayout l;
  l.world = world;
  l.scale = std::min(max_plot_width / world.width(), max_plot_height / world.height());
  const double plot_w = world.width() * l.scale, plot_h = world.height() * l.scale;
  l.width = static_cast<int>(std::ceil(margins.left + plot_w + margins.right));
  l.height = static_cast<int>(std::ceil(margins.top + plot_h + margins.bottom));
  l.origin_u = margins.left - l.scale * world.min_x;
  l.origin_v = margins.top + l.scale * world.max_y;
  return l;
}

std::vector<Vec2> box_corners(const Box& box) {
  const auto c = box.corners();
  return {c.begin(), c.end()};
}

std::vector<Vec2> slab_corners(const Slab& slab) {
  const Eigen::Matrix3d R = slab.rotation();
  std::vector<Vec2> out;
  for (const auto& [u, v] : {std::pair{1.0, 1.0}, {-1.0, 1.0}, {-1.0, -1.0}, {1.0, -1.0}}) {
    const Eigen::Vector3d p = slab.centre + R * Eigen::Vector3d(u * slab.half.x(), v * slab.half.y(), slab.half.z());
    out.emplace_back(p.x(), p.y());
  }
  return out;
}

Canvas::Canvas(const std::string& path, const FigureLayout& layout) : path_(path), layout_(layout) {
  const std::string ext = lower_extension(path);
  if (ext == ".png") {
    surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, layout.width, layout.height);
  } else if (ext == ".svg") {
    svg_ = true;
    surface_ = cairo_svg_surface_create_for_stream(append_bytes, &svg_bytes_, layout.width, layout.height);
  } else {
    throw UserError("cannot write figure " + path + ": unsupported extension '" + ext + "' (use .png or .svg)");
  }
  const cairo_status_t st = cairo_surface_status(surface_);
  if (st != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface_);
    surface_ = nullptr;
    check(st);
  }
  cr_ = cairo_create(surface_);
  set(kBackground);
  cairo_paint(cr_);
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
}

Canvas::~Canvas() {
  if (cr_) cairo_destroy(cr_);
  if (surface_) cairo_surface_destroy(surface_);
}

void Canvas::check(cairo_status_t status) const {
  if (status != CAIRO_STATUS_SUCCESS)
    throw UserError("cannot write '" + path_ + "': " + cairo_status_to_string(status));
}

void Canvas::set(const Rgb& c, double alpha) { cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha); }

void Canvas::clip_to_plot(bool on) {
  if (on == clipped_) return;
  clipped_ = on;
  if (on) {
    cairo_save(cr_);
    cairo_rectangle(cr_, plot_left(), plot_top(), plot_right() - plot_left(), plot_bottom() - plot_top());
    cairo_clip(cr_);
  } else {
    cairo_restore(cr_);
  }
}

void Canvas::path_polygon(const std::vector<Vec2>& world) {
  cairo_new_path(cr_);
  for (const Vec2& p : world) {
    const Vec2 q = px(p);
    cairo_line_to(cr_, q.x(), q.y());
  }
  cairo_close_path(cr_);
}

void Canvas::polygon(const std::vector<Vec2>& world, const Rgb& fill, double alpha, const Rgb& stroke,
                     double stroke_px) {
  if (world.size() < 3) return;
  path_polygon(world);
  set(fill, alpha);
  if (stroke_px > 0.0) {
    cairo_fill_preserve(cr_);
    set(stroke);
    cairo_set_line_width(cr_, stroke_px);
    cairo_stroke(cr_);
  } else {
    cairo_fill(cr_);
  }
}

void Canvas::outline(const std::vector<Vec2>& world, const Rgb& colour, double width_px, bool dashed) {
  if (world.size() < 2) return;
  path_polygon(world);
  set(colour);
  cairo_set_line_width(cr_, width_px);
  if (dashed) {
    const double dash[] = {kDashOnPx, kDashOffPx};
    cairo_set_dash(cr_, dash, 2, 0.0);
  }
  cairo_stroke(cr_);
  cairo_set_dash(cr_, nullptr, 0, 0.0);
}

void Canvas::polyline(const std::vector<Vec2>& world, const Rgb& colour, double width_px, double alpha) {
  if (world.size() < 2) return;
  cairo_new_path(cr_);
  for (const Vec2& p : world) {
    const Vec2 q = px(p);
    cairo_line_to(cr_, q.x(), q.y());
  }
  set(colour, alpha);
  cairo_set_line_width(cr_, width_px);
  cairo_stroke(cr_);
}

void Canvas::dot(const Vec2& world, double radius_px, const Rgb& fill, const Rgb& outline, double outline_px) {
  const Vec2 q = px(world);
  cairo_new_path(cr_);
  cairo_arc(cr_, q.x(), q.y(), radius_px, 0.0, 2.0 * std::numbers::pi);
  set(fill);
  if (outline_px > 0.0) {
    cairo_fill_preserve(cr_);
    set(outline);
    cairo_set_line_width(cr_, outline_px);
    cairo_stroke(cr_);
  } else {
    cairo_fill(cr_);
  }
}

namespace {
void star_path(cairo_t* cr, double u, double v, double r) {
  cairo_new_path(cr);
  for (int k = 0; k < 10; ++k) {
    const double a = -0.5 * std::numbers::pi + k * std::numbers::pi / 5.0;
    const double rr = (k % 2 == 0) ? r : kStarInnerRatio * r;
    cairo_line_to(cr, u + rr * std::cos(a), v + rr * std::sin(a));
  }
  cairo_close_path(cr);
}
}  // namespace

void Canvas::star(const Vec2& world, double radius_px, const Rgb& fill, const Rgb& outline) {
  const Vec2 q = px(world);
  star_path(cr_, q.x(), q.y(), radius_px);
  set(fill);
  cairo_fill_preserve(cr_);
  set(outline);
  cairo_set_line_width(cr_, 1.0);
  cairo_stroke(cr_);
}

void Canvas::arrow(const Vec2& a, const Vec2& b, const Rgb& colour, double width_px) {
  const Vec2 pa = px(a), pb = px(b);
  const Vec2 d = pb - pa;
  const double len = d.norm();
  if (len < 1e-6) return;
  const Vec2 dir = d / len, nrm{-dir.y(), dir.x()};
  const double head = std::min(kArrowHeadPx, 0.5 * len);
  const Vec2 base = pb - head * dir;
  set(colour);
  cairo_set_line_width(cr_, width_px);
  cairo_new_path(cr_);
  cairo_move_to(cr_, pa.x(), pa.y());
  cairo_line_to(cr_, base.x(), base.y());
  cairo_stroke(cr_);
  const Vec2 l = base + 0.5 * head * nrm, r = base - 0.5 * head * nrm;
  cairo_new_path(cr_);
  cairo_move_to(cr_, pb.x(), pb.y());
  cairo_line_to(cr_, l.x(), l.y());
  cairo_line_to(cr_, r.x(), r.y());
  cairo_close_path(cr_);
  cairo_fill(cr_);
}

void Canvas::pixel_rect(double u, double v, double w, double h, const Rgb& fill, double alpha) {
  cairo_new_path(cr_);
  cairo_rectangle(cr_, u, v, w, h);
  set(fill, alpha);
  cairo_fill(cr_);
}

void Canvas::pixel_line(double u0, double v0, double u1, double v1, const Rgb& colour, double width_px) {
  cairo_new_path(cr_);
  cairo_move_to(cr_, u0, v0);
  cairo_line_to(cr_, u1, v1);
  set(colour);
  cairo_set_line_width(cr_, width_px);
  cairo_stroke(cr_);
}

void Canvas::text(double u, double v, const std::string& s, double size, HAlign h, VAlign va, const Rgb& colour,
                  bool bold, double angle) {
  cairo_select_font_face(cr_, kFontFamily, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size);
  cairo_text_extents_t te;
  cairo_text_extents(cr_, s.c_str(), &te);
  cairo_font_extents_t fe;
  cairo_font_extents(cr_, &fe);
  double dx = 0.0, dy = 0.0;
  if (h == HAlign::centre) dx = -0.5 * te.x_advance;
  if (h == HAlign::right) dx = -te.x_advance;
  if (va == VAlign::top) dy = fe.ascent;
  if (va == VAlign::middle) dy = 0.5 * (fe.ascent - fe.descent);
  cairo_save(cr_);
  cairo_translate(cr_, u, v);
  cairo_rotate(cr_, -angle);
  cairo_move_to(cr_, dx, dy);
  set(colour);
  cairo_show_text(cr_, s.c_str());
  cairo_restore(cr_);
}

void Canvas::axes(double x_label_offset_px) {
  const double l = plot_left(), r = plot_right(), t = plot_top(), b = plot_bottom();
  const Rect& w = layout_.world;
  const double step = nice_step(kMinTickSpacingPx / layout_.scale);
  for (double x = std::ceil(w.min_x / step - 1e-9) * step; x <= w.max_x + 1e-9 * step; x += step) {
    const double u = px({x, 0.0}).x();
    pixel_line(u, b, u, b + kTickLengthPx, kFrame, kFrameWidthPx);
    text(u, b + x_label_offset_px, tick_label(x, step), kTickLabelSize, HAlign::centre, VAlign::top, kInk);
  }
  for (double y = std::ceil(w.min_y / step - 1e-9) * step; y <= w.max_y + 1e-9 * step; y += step) {
    const double v = px({0.0, y}).y();
    pixel_line(l - kTickLengthPx, v, l, v, kFrame, kFrameWidthPx);
    text(l - kTickLengthPx - 3.0, v, tick_label(y, step), kTickLabelSize, HAlign::right, VAlign::middle, kInk);
  }
  text(0.5 * (l + r), b + x_label_offset_px + kTickLabelSize + 6.0, "x [m]", kAxisNameSize, HAlign::centre, VAlign::top,
       kInk);
  text(l - 48.0, 0.5 * (t + b), "y [m]", kAxisNameSize, HAlign::centre, VAlign::middle, kInk, false,
       0.5 * std::numbers::pi);
  cairo_new_path(cr_);
  cairo_rectangle(cr_, l, t, r - l, b - t);
  set(kFrame);
  cairo_set_line_width(cr_, kFrameWidthPx);
  cairo_stroke(cr_);
}

void Canvas::title(const std::string& s, double v) {
  text(0.5 * (plot_left() + plot_right()), v, s, kTitleSize, HAlign::centre, VAlign::top, kInk, true);
}

namespace {
void select_legend_font(cairo_t* cr) {
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, kLegendTextSize);
}

Vec2 measure_legend(cairo_t* cr, const std::vector<LegendEntry>& entries) {
  select_legend_font(cr);
  double text_w = 0.0;
  for (const LegendEntry& e : entries) {
    cairo_text_extents_t te;
    cairo_text_extents(cr, e.label.c_str(), &te);
    text_w = std::max(text_w, te.x_advance);
  }
  return {3.0 * kLegendPadPx + kLegendGlyphPx + text_w,
          2.0 * kLegendPadPx + kLegendRowPx * static_cast<double>(entries.size())};
}
}  // namespace

Vec2 legend_size(const std::vector<LegendEntry>& entries) {
  cairo_surface_t* scratch = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(scratch);
  const Vec2 size = measure_legend(cr, entries);
  cairo_destroy(cr);
  cairo_surface_destroy(scratch);
  return size;
}

void Canvas::legend(double u, double v, const std::vector<LegendEntry>& entries) {
  const Vec2 size = measure_legend(cr_, entries);
  const double w = size.x(), h = size.y();
  cairo_new_path(cr_);
  cairo_rectangle(cr_, u, v, w, h);
  set(kBackground, 0.9);
  cairo_fill_preserve(cr_);
  set(kLegendFrame);
  cairo_set_line_width(cr_, 1.0);
  cairo_stroke(cr_);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double cv = v + kLegendPadPx + (static_cast<double>(i) + 0.5) * kLegendRowPx;
    const double g0 = u + kLegendPadPx, g1 = g0 + kLegendGlyphPx, gc = 0.5 * (g0 + g1);
    switch (e.glyph) {
      case LegendEntry::Glyph::line: pixel_line(g0, cv, g1, cv, e.colour, 2.5); break;
      case LegendEntry::Glyph::dashed_outline: {
        cairo_new_path(cr_);
        cairo_rectangle(cr_, g0 + 2.0, cv - 6.0, kLegendGlyphPx - 4.0, 12.0);
        set(e.colour);
        cairo_set_line_width(cr_, 1.5);
        const double dash[] = {4.0, 3.0};
        cairo_set_dash(cr_, dash, 2, 0.0);
        cairo_stroke(cr_);
        cairo_set_dash(cr_, nullptr, 0, 0.0);
        break;
      }
      case LegendEntry::Glyph::patch: pixel_rect(g0 + 2.0, cv - 6.0, kLegendGlyphPx - 4.0, 12.0, e.colour); break;
      case LegendEntry::Glyph::star:
        star_path(cr_, gc, cv, 8.0);
        set(e.colour);
        cairo_fill(cr_);
        break;
      case LegendEntry::Glyph::dot:
        cairo_new_path(cr_);
        cairo_arc(cr_, gc, cv, 4.5, 0.0, 2.0 * std::numbers::pi);
        set(kBackground);
        cairo_fill_preserve(cr_);
        set(e.colour);
        cairo_set_line_width(cr_, 1.5);
        cairo_stroke(cr_);
        break;
    }
    text(g1 + kLegendPadPx, cv, e.label, kLegendTextSize, HAlign::left, VAlign::middle, kInk);
  }
}

void Canvas::finish() {
  clip_to_plot(false);
  check(cairo_status(cr_));
  std::string bytes;
  if (svg_) {
    cairo_surface_finish(surface_);
    check(cairo_surface_status(surface_));
    bytes.swap(svg_bytes_);
  } else {
    cairo_surface_flush(surface_);
    check(cairo_surface_write_to_png_stream(surface_, append_bytes, &bytes));
  }
  write_file_atomic(path_, bytes);
}

}  // namespace tandem
