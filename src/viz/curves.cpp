#include "viz/curves.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>

#include "core/error.h"
#include "core/io.h"
#include "train/train_config.h"
#include "viz/canvas.h"

namespace tandem {
namespace {

constexpr const char* kTermPrefix = "term_";

// Grid of panels: kGridColumns x kGridRows cells, each a plot area with its margins.
constexpr int kGridColumns = 5;
constexpr int kSeriesColumns = 3;  // panels per row of a series figure
constexpr int kGridRows = 2;
constexpr double kPlotWidthPx = 300.0;
constexpr double kPlotHeightPx = 190.0;
constexpr Margins kPanelMargins{72.0, 22.0, 34.0, 50.0};
constexpr double kFigurePadPx = 12.0;
constexpr double kFigureTitleHeightPx = 48.0;
constexpr double kFigureTitleV = 14.0;
constexpr double kFigureTitleSize = 17.0;
constexpr double kPanelTitleSize = 14.0;
constexpr double kPanelTitleGapPx = 8.0;  ///< between a panel's title and its plot area
constexpr double kTickLabelSize = 11.0;
constexpr double kAxisNameSize = 12.0;
constexpr double kTickLengthPx = 4.0;
constexpr double kTickLabelGapPx = 3.0;
constexpr double kAxisNameOffsetPx = 22.0;  ///< below the x tick labels' top
constexpr int kTargetTicks = 5;
constexpr int kMaxLabelledDecades = 2;  ///< a log axis over at most this many decades also marks 2 and 5
constexpr double kYPadFraction = 0.06;
constexpr double kLegendGapPx = 14.0;

// Curves.
constexpr Rgb kInk{0.1, 0.1, 0.1};
constexpr Rgb kFrame{0.25, 0.25, 0.25};
constexpr Rgb kGridLine{0.9, 0.9, 0.9};
constexpr Rgb kCurve = rgb_hex(0x1f77b4);
constexpr Rgb kLearningRateCurve = rgb_hex(0x9467bd);
constexpr Rgb kSuccessCurve = rgb_hex(0x2ca02c);
constexpr Rgb kLevelCurve = rgb_hex(0xd62728);
constexpr Rgb kThroughputCurve = rgb_hex(0x8c564b);
constexpr std::array<Rgb, 10> kTermPalette{rgb_hex(0x1f77b4), rgb_hex(0xff7f0e), rgb_hex(0x2ca02c), rgb_hex(0xd62728),
                                           rgb_hex(0x9467bd), rgb_hex(0x8c564b), rgb_hex(0xe377c2), rgb_hex(0x7f7f7f),
                                           rgb_hex(0xbcbd22), rgb_hex(0x17becf)};
constexpr double kGridLinePx = 1.0;
constexpr double kFramePx = 1.0;
constexpr double kRawLinePx = 1.0;
constexpr double kRawAlphaUnderSmooth = 0.3;  ///< the per-iteration line when a moving mean is drawn over it
constexpr double kSmoothLinePx = 2.0;
constexpr double kSinglePointDotPx = 3.0;
constexpr int kSmoothDivisor = 50;  ///< moving-mean window: rows / kSmoothDivisor iterations
constexpr int kMaxSmoothWindow = 50;

// ---- reading ----------------------------------------------------------------------------------------

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

bool is_term_column(const std::string& c) {
  const std::string prefix = kTermPrefix;
  return c.size() > prefix.size() && c.compare(0, prefix.size(), prefix) == 0;
}

// ---- drawing ----------------------------------------------------------------------------------------

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

/// Smallest 1, 2 or 5 times a power of ten that is at least `raw`.
double nice_step(double raw) {
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw * (1.0 - 1e-9)) return m * p;
  return 10.0 * p;
}

/// Ticks of a linear axis over [lo, hi]: about kTargetTicks multiples of a nice step (at least `min_step`).
std::vector<double> linear_ticks(double lo, double hi, double min_step, double& step) {
  step = std::max(nice_step((hi - lo) / kTargetTicks), min_step);
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-9 * step ? 0.0 : t);
  return ticks;
}

/// A linear tick label: thousands as "k", millions as "M", as many decimals as the step needs.
std::string linear_label(double v, double step, double max_abs) {
  double div = 1.0;
  const char* suffix = "";
  if (max_abs >= 1e7)
    div = 1e6, suffix = "M";
  else if (max_abs >= 1e4)
    div = 1e3, suffix = "k";
  if (std::abs(v) < 1e-9 * step) return "0";
  const double s = step / div;
  const int decimals = s >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(s) - 1e-9));
  if (decimals > 4) return format("%.2g", v / div) + suffix;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f%s", decimals, v / div, suffix);
  return buf;
}

/// A log-axis label of m 10^e: plain for 0.01 .. 1000, "2e-4" otherwise.
std::string log_label(int m, int e) {
  if (e >= -2 && e <= 3) return format("%g", m * std::pow(10.0, e));
  return std::to_string(m) + "e" + std::to_string(e);
}

/// Centred moving mean over `window` values, ignoring non-finite ones (NaN where none is finite).
std::vector<double> moving_mean(const std::vector<double>& v, int window) {
  const int n = static_cast<int>(v.size()), half = window / 2;
  std::vector<double> out(v.size(), std::numeric_limits<double>::quiet_NaN());
  for (int i = 0; i < n; ++i) {
    double sum = 0.0;
    int count = 0;
    for (int k = std::max(0, i - half); k <= std::min(n - 1, i + half); ++k)
      if (std::isfinite(v[k])) sum += v[k], ++count;
    if (count > 0) out[i] = sum / count;
  }
  return out;
}

struct Series {
  std::string column, label;
  Rgb colour;
  bool smooth = true;  ///< draw a moving mean over the per-iteration line
};

struct PanelSpec {
  std::string title;
  std::vector<Series> series;
  int row = 0, col = 0, col_span = 1;
  bool log_y = false;
  std::vector<double> include_y{};  ///< values the y range always covers (e.g. 0 and 1 for a rate)
  bool legend = false;
  std::string x_label = "iteration";
};

/// A world point of the figure's identity layout at pixel (u, v): Canvas::px maps (x, y) to (x, -y).
Vec2 at(double u, double v) { return {u, -v}; }

/// One panel's plot area in pixels and its data ranges.
class Panel {
 public:
  Panel(double left, double top, double width, double height, double x0, double x1, double y0, double y1, bool log_y)
      : left_(left), top_(top), w_(width), h_(height), x0_(x0), x1_(x1), y0_(y0), y1_(y1), log_(log_y) {}
  double u(double x) const { return left_ + (x - x0_) / (x1_ - x0_) * w_; }
  double v(double y) const {
    const double t =
        log_ ? (std::log10(y) - std::log10(y0_)) / (std::log10(y1_) - std::log10(y0_)) : (y - y0_) / (y1_ - y0_);
    return top_ + h_ - t * h_;
  }
  bool plottable(double y) const { return std::isfinite(y) && (!log_ || y > 0.0); }
  double left() const { return left_; }
  double right() const { return left_ + w_; }
  double top() const { return top_; }
  double bottom() const { return top_ + h_; }
  double x0() const { return x0_; }
  double x1() const { return x1_; }
  double y0() const { return y0_; }
  double y1() const { return y1_; }
  bool log_y() const { return log_; }

 private:
  double left_, top_, w_, h_, x0_, x1_, y0_, y1_;
  bool log_;
};

/// Strokes y(x) as polylines broken where y cannot be plotted; a lone point becomes a dot.
void draw_curve(Canvas& c, const Panel& p, const std::vector<double>& x, const std::vector<double>& y,
                const Rgb& colour, double width_px, double alpha) {
  std::vector<Vec2> run;
  const auto flush = [&] {
    if (run.size() == 1)
      c.dot(run.front(), kSinglePointDotPx, colour, colour, 0.0);
    else
      c.polyline(run, colour, width_px, alpha);
    run.clear();
  };
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (p.plottable(y[i]))
      run.push_back(at(p.u(x[i]), p.v(y[i])));
    else
      flush();
  }
  flush();
}

/// The y range of a panel: its finite (positive on a log axis) values and include_y, padded or widened to
/// whole decades.
void y_range(const PanelSpec& spec, const std::vector<std::vector<double>>& ys, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& y : ys)
    for (double v : y)
      if (std::isfinite(v) && (!spec.log_y || v > 0.0)) lo = std::min(lo, v), hi = std::max(hi, v);
  for (double v : spec.include_y) lo = std::min(lo, v), hi = std::max(hi, v);
  if (spec.log_y) {
    if (!std::isfinite(lo)) lo = 1e-4, hi = 1e-3;
    lo = std::pow(10.0, std::floor(std::log10(lo) + 1e-9));
    hi = std::pow(10.0, std::ceil(std::log10(hi) - 1e-9));
    if (hi <= lo) hi = 10.0 * lo;
    return;
  }
  if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
  if (hi - lo < 1e-12) {
    const double pad = std::max(0.1 * std::abs(hi), 1e-3);
    lo -= pad, hi += pad;
  }
  const double pad = kYPadFraction * (hi - lo);
  lo -= pad, hi += pad;
}

void draw_axes(Canvas& c, const Panel& p, const std::string& x_label) {
  double step = 0.0;
  if (p.log_y()) {
    const int e0 = static_cast<int>(std::lround(std::log10(p.y0())));
    const int e1 = static_cast<int>(std::lround(std::log10(p.y1())));
    for (int e = e0; e <= e1; ++e)
      for (int m : {1, 2, 5}) {
        if (m != 1 && (e == e1 || e1 - e0 > kMaxLabelledDecades)) continue;
        const double v = p.v(m * std::pow(10.0, e));
        c.pixel_line(p.left(), v, p.right(), v, kGridLine, kGridLinePx);
        c.pixel_line(p.left() - kTickLengthPx, v, p.left(), v, kFrame, kFramePx);
        c.text(p.left() - kTickLengthPx - kTickLabelGapPx, v, log_label(m, e), kTickLabelSize, HAlign::right,
               VAlign::middle, kInk);
      }
  } else {
    const std::vector<double> ticks = linear_ticks(p.y0(), p.y1(), 0.0, step);
    double max_abs = 0.0;
    for (double t : ticks) max_abs = std::max(max_abs, std::abs(t));
    for (double t : ticks) {
      const double v = p.v(t);
      c.pixel_line(p.left(), v, p.right(), v, kGridLine, kGridLinePx);
      c.pixel_line(p.left() - kTickLengthPx, v, p.left(), v, kFrame, kFramePx);
      c.text(p.left() - kTickLengthPx - kTickLabelGapPx, v, linear_label(t, step, max_abs), kTickLabelSize,
             HAlign::right, VAlign::middle, kInk);
    }
  }
  const std::vector<double> xticks = linear_ticks(p.x0(), p.x1(), 1.0, step);
  double max_abs = 0.0;
  for (double t : xticks) max_abs = std::max(max_abs, std::abs(t));
  for (double t : xticks) {
    const double u = p.u(t);
    c.pixel_line(u, p.bottom(), u, p.bottom() + kTickLengthPx, kFrame, kFramePx);
    c.text(u, p.bottom() + kTickLengthPx + kTickLabelGapPx, linear_label(t, step, max_abs), kTickLabelSize,
           HAlign::centre, VAlign::top, kInk);
  }
  c.text(0.5 * (p.left() + p.right()), p.bottom() + kAxisNameOffsetPx, x_label, kAxisNameSize, HAlign::centre,
         VAlign::top, kInk);
}

void draw_frame(Canvas& c, const Panel& p) {
  c.pixel_line(p.left(), p.top(), p.right(), p.top(), kFrame, kFramePx);
  c.pixel_line(p.right(), p.top(), p.right(), p.bottom(), kFrame, kFramePx);
  c.pixel_line(p.right(), p.bottom(), p.left(), p.bottom(), kFrame, kFramePx);
  c.pixel_line(p.left(), p.bottom(), p.left(), p.top(), kFrame, kFramePx);
}

std::vector<LegendEntry> legend_of(const PanelSpec& spec) {
  std::vector<LegendEntry> entries;
  for (const Series& s : spec.series) entries.push_back({LegendEntry::Glyph::line, s.colour, s.label});
  return entries;
}

void draw_panel(Canvas& c, const PanelSpec& spec, const TrainingLog& log, const std::vector<double>& x, int window) {
  const double cell_w = kPanelMargins.left + kPlotWidthPx + kPanelMargins.right;
  const double cell_h = kPanelMargins.top + kPlotHeightPx + kPanelMargins.bottom;
  const double cell_u = kFigurePadPx + spec.col * cell_w, cell_v = kFigureTitleHeightPx + spec.row * cell_h;
  const std::vector<LegendEntry> legend = spec.legend ? legend_of(spec) : std::vector<LegendEntry>{};
  const double legend_w = legend.empty() ? 0.0 : legend_size(legend).x() + kLegendGapPx;
  const double plot_w = spec.col_span * cell_w - kPanelMargins.left - kPanelMargins.right - legend_w;

  std::vector<std::vector<double>> ys;
  for (const Series& s : spec.series) ys.push_back(log.values(s.column));
  double x0 = x.front(), x1 = x.back();
  for (double v : x) x0 = std::min(x0, v), x1 = std::max(x1, v);
  if (x1 - x0 < 1.0) x0 -= 0.5, x1 += 0.5;
  double y0 = 0.0, y1 = 1.0;
  y_range(spec, ys, y0, y1);
  const Panel p(cell_u + kPanelMargins.left, cell_v + kPanelMargins.top, plot_w, kPlotHeightPx, x0, x1, y0, y1,
                spec.log_y);

  draw_axes(c, p, spec.x_label);
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const Series& s = spec.series[k];
    const bool smooth = s.smooth && window > 1;
    const bool many = spec.series.size() > 1;
    if (!(smooth && many)) draw_curve(c, p, x, ys[k], s.colour, kRawLinePx, smooth ? kRawAlphaUnderSmooth : 1.0);
    if (smooth) draw_curve(c, p, x, moving_mean(ys[k], window), s.colour, kSmoothLinePx, 1.0);
  }
  draw_frame(c, p);
  c.text(0.5 * (p.left() + p.right()), p.top() - kPanelTitleGapPx, spec.title, kPanelTitleSize, HAlign::centre,
         VAlign::baseline, kInk, true);
  if (!legend.empty()) c.legend(p.right() + kLegendGapPx, p.top(), legend);
}

/// "mean_episode_sum" labels: a term column's name without its prefix.
std::string term_label(const std::string& column) { return column.substr(std::string(kTermPrefix).size()); }

}  // namespace

int TrainingLog::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

std::vector<double> TrainingLog::values(const std::string& name) const {
  const int j = column(name);
  TANDEM_CHECK(j >= 0, "no column " + name + " in " + source);
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(r[j]);
  return out;
}

const std::vector<std::string>& training_log_fixed_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c(kTrainLogHeadColumns.begin(), kTrainLogHeadColumns.end());
    c.insert(c.end(), kTrainLogTailColumns.begin(), kTrainLogTailColumns.end() - kTrainLogLaterColumns);
    return c;
  }();
  return columns;
}

const std::vector<std::string>& training_log_later_columns() {
  static const std::vector<std::string> columns(kTrainLogTailColumns.end() - kTrainLogLaterColumns,
                                                kTrainLogTailColumns.end());
  return columns;
}

TrainingLog read_training_log(const std::string& csv_path) {
  const std::string text = read_user_file(csv_path, kLogFile);
  std::vector<std::string> lines;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t nl = text.find('\n', start);
    lines.push_back(text.substr(start, nl == std::string::npos ? std::string::npos : nl - start));
    start = nl == std::string::npos ? text.size() : nl + 1;
  }
  const bool last_terminated = !text.empty() && text.back() == '\n';
  if (lines.empty() || trim(lines.front()).empty())
    throw UserError(csv_path + ": empty training log (no header row of column names)");

  TrainingLog log;
  log.source = csv_path;
  log.columns = split_csv(lines.front());
  const std::vector<std::string>& fixed = training_log_fixed_columns();
  const std::vector<std::string>& later = training_log_later_columns();
  std::set<std::string> seen;
  for (const std::string& c : log.columns) {
    if (!seen.insert(c).second) throw UserError(csv_path + ":1: duplicate column '" + c + "'");
    if (std::find(fixed.begin(), fixed.end(), c) == fixed.end() &&
        std::find(later.begin(), later.end(), c) == later.end() && !is_term_column(c))
      throw UserError(csv_path + ":1: unknown column '" + c + "' (not a column of tandem train's log.csv)");
  }
  for (const std::string& c : fixed)
    if (!seen.count(c)) throw UserError(csv_path + ":1: missing column '" + c + "'");

  const std::size_t n = log.columns.size();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (trim(lines[i]).empty()) continue;
    const std::vector<std::string> fields = split_csv(lines[i]);
    const std::string where = csv_path + ":" + std::to_string(i + 1);
    const bool unterminated_last = i + 1 == lines.size() && !last_terminated;
    if (fields.size() < n && unterminated_last) continue;
    if (fields.size() != n)
      throw UserError(where + ": " + std::to_string(fields.size()) + " fields, expected " + std::to_string(n) +
                      " (one per header column)");
    std::vector<double> row(n);
    for (std::size_t j = 0; j < n; ++j) {
      char* end = nullptr;
      row[j] = std::strtod(fields[j].c_str(), &end);
      if (fields[j].empty() || end != fields[j].c_str() + fields[j].size())
        throw UserError(where + ": column '" + log.columns[j] + "' must be a number, got '" + fields[j] + "'");
    }
    log.rows.push_back(std::move(row));
  }
  if (log.rows.empty()) throw UserError(csv_path + ": no logged iterations (only the header row)");
  return log;
}

TrainingLog mask_unmeasured_episode_stats(TrainingLog log) {
  const int episodes = log.column("episodes");
  if (episodes < 0) return log;
  std::vector<int> stats;
  for (int j = 0; j < static_cast<int>(log.columns.size()); ++j) {
    const std::string& c = log.columns[j];
    if (c == "mean_return" || c == "mean_episode_length_s" || c == "success_rate" || is_term_column(c))
      stats.push_back(j);
  }
  for (auto& row : log.rows)
    if (row[episodes] == 0.0)
      for (int j : stats) row[j] = std::numeric_limits<double>::quiet_NaN();
  return log;
}

void draw_learning_curves(const std::string& csv_path, const std::string& out_path) {
  const TrainingLog log = mask_unmeasured_episode_stats(read_training_log(csv_path));
  const std::vector<double> x = log.values("iteration");

  std::vector<Series> terms;
  for (const std::string& c : log.columns)
    if (is_term_column(c))
      terms.push_back(
          {.column = c, .label = term_label(c), .colour = kTermPalette[terms.size() % kTermPalette.size()]});
  const auto one = [](const char* column, const Rgb& colour, bool smooth = true) {
    return std::vector<Series>{{.column = column, .label = "", .colour = colour, .smooth = smooth}};
  };
  const std::vector<PanelSpec> panels{
      {.title = "mean return", .series = one("mean_return", kCurve), .row = 0, .col = 0},
      {.title = "success rate",
       .series = one("success_rate", kSuccessCurve),
       .row = 0,
       .col = 1,
       .include_y = {0.0, 1.0}},
      {.title = "mean curriculum level",
       .series = one("mean_level", kLevelCurve),
       .row = 0,
       .col = 2,
       .include_y = {0.0}},
      {.title = "value loss", .series = one("value_loss", kCurve), .row = 0, .col = 3, .include_y = {0.0}},
      {.title = "mean action std", .series = one("mean_std", kCurve), .row = 0, .col = 4},
      {.title = "reward terms: mean episode sum",
       .series = terms,
       .row = 1,
       .col = 0,
       .col_span = 2,
       .include_y = {0.0},
       .legend = true},
      {.title = "KL divergence", .series = one("kl", kCurve), .row = 1, .col = 2, .include_y = {0.0}},
      {.title = "learning rate (log scale)",
       .series = one("learning_rate", kLearningRateCurve, false),
       .row = 1,
       .col = 3,
       .log_y = true},
      {.title = "env steps / s",
       .series = one("env_steps_per_s", kThroughputCurve),
       .row = 1,
       .col = 4,
       .include_y = {0.0}},
  };

  FigureLayout layout;
  layout.width = static_cast<int>(
      std::ceil(2.0 * kFigurePadPx + kGridColumns * (kPanelMargins.left + kPlotWidthPx + kPanelMargins.right)));
  layout.height = static_cast<int>(std::ceil(
      kFigureTitleHeightPx + kGridRows * (kPanelMargins.top + kPlotHeightPx + kPanelMargins.bottom) + kFigurePadPx));
  layout.world = Rect{0.0, -static_cast<double>(layout.height), static_cast<double>(layout.width), 0.0};
  Canvas c(out_path, layout);

  const int window = std::clamp(static_cast<int>(log.rows.size()) / kSmoothDivisor, 1, kMaxSmoothWindow);
  for (const PanelSpec& spec : panels) draw_panel(c, spec, log, x, window);

  const double elapsed_min = log.values("elapsed_s").back() / 60.0;
  std::string title = csv_path;
  title += ": iterations " + format("%.0f", x.front()) + "-" + format("%.0f", x.back()) + ", " +
           format("%.1f", elapsed_min) + " min elapsed";
  if (window > 1) title += "; thin: per iteration, thick: mean over " + std::to_string(window) + " iterations";
  c.text(0.5 * layout.width, kFigureTitleV, title, kFigureTitleSize, HAlign::centre, VAlign::top, kInk, true);
  c.finish();
}

void draw_series_figure(const TrainingLog& data, const std::string& x_column, const std::string& x_label,
                        const std::vector<SeriesPanel>& panels, const std::string& title, const std::string& out_path) {
  TANDEM_CHECK(!panels.empty() && !data.rows.empty(), "a series figure needs panels and data");
  const std::vector<double> x = data.values(x_column);
  const int columns = std::min<int>(kSeriesColumns, static_cast<int>(panels.size()));
  std::vector<PanelSpec> specs;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    PanelSpec spec{
        .title = panels[k].title, .row = static_cast<int>(k) / columns, .col = static_cast<int>(k) % columns};
    for (std::size_t j = 0; j < panels[k].columns.size(); ++j)
      spec.series.push_back({.column = panels[k].columns[j],
                             .label = j < panels[k].labels.size() ? panels[k].labels[j] : panels[k].columns[j],
                             .colour = kTermPalette[j % kTermPalette.size()],
                             .smooth = false});
    spec.include_y = {0.0};
    spec.x_label = x_label;
    specs.push_back(spec);
  }
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  FigureLayout layout;
  layout.width = static_cast<int>(
      std::ceil(2.0 * kFigurePadPx + columns * (kPanelMargins.left + kPlotWidthPx + kPanelMargins.right)));
  layout.height = static_cast<int>(std::ceil(
      kFigureTitleHeightPx + rows * (kPanelMargins.top + kPlotHeightPx + kPanelMargins.bottom) + kFigurePadPx));
  layout.world = Rect{0.0, -static_cast<double>(layout.height), static_cast<double>(layout.width), 0.0};
  Canvas c(out_path, layout);
  for (const PanelSpec& spec : specs) draw_panel(c, spec, data, x, 1);
  c.text(0.5 * layout.width, kFigureTitleV, title, kFigureTitleSize, HAlign::centre, VAlign::top, kInk, true);
  c.finish();
}

}  // namespace tandem
