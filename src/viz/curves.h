#pragma once
// Learning curves of a training run: `tandem train`'s log.csv read strictly and drawn as a grid of panels over
// the iteration (return, success, curriculum level, reward terms, value loss, KL, learning rate, action std,
// env throughput), as PNG or SVG by the file extension.
#include <string>
#include <vector>

namespace tandem {

/// A training log as numbers: the header's column names and one row of values per logged iteration.
struct TrainingLog {
  std::string source;                     ///< the file it was read from
  std::vector<std::string> columns;       ///< header order
  std::vector<std::vector<double>> rows;  ///< rows[i][j] is column j of the i-th logged iteration
  /// Index of `name` in `columns`, or -1.
  int column(const std::string& name) const;
  /// Every value of column `name` (which must exist), in row order.
  std::vector<double> values(const std::string& name) const;
};

/// Column names every log.csv has besides its term_<name> columns (train_log_columns without the terms and
/// without training_log_later_columns).
const std::vector<std::string>& training_log_fixed_columns();
/// Columns train_log_columns gained after the first shipped logs (the distillation's distill_loss and
/// moving_teacher_share): known, read when present, not required of older logs.
const std::vector<std::string>& training_log_later_columns();

/// Reads a log.csv. A missing file, a header without rows, a duplicated, unknown (neither a fixed column nor
/// term_<name>) or missing column, a row with the wrong field count or a non-number is a UserError naming the
/// file (and line and column). An unterminated last row that is short is skipped (a log being written).
TrainingLog read_training_log(const std::string& csv_path);

/// The log with the episode statistics (mean_return, mean_episode_length_s, success_rate, term_*) of iterations
/// in which no episode finished set to NaN: they were not measured, and the figures leave them out.
TrainingLog mask_unmeasured_episode_stats(TrainingLog log);

/// Draws the learning curves of the log at `csv_path` into `out_path` (.png or .svg); errors as
/// read_training_log, and a bad extension or unwritable file as the other figures.
void draw_learning_curves(const std::string& csv_path, const std::string& out_path);

/// One panel of a series figure: `columns` of the data over its x column, with legend `labels`.
struct SeriesPanel {
  std::string title;
  std::vector<std::string> columns, labels;
};

/// Draws `panels` (three per row, series in the learning curves' palette order, no legend: say in `title`
/// which colour is which) over `x_column` of `data` (any columns; e.g. the step responses of
/// `tandem bench locomotion` over time), as PNG or SVG by the extension of `out_path`.
void draw_series_figure(const TrainingLog& data, const std::string& x_column, const std::string& x_label,
                        const std::vector<SeriesPanel>& panels, const std::string& title, const std::string& out_path);

}  // namespace tandem
