#pragma once
// Strict YAML reading: every key must be known, typed and in range. Errors name the file, the line, the
// key path and the bad value, e.g. "configs/paper.yaml:14: paths.R_wp must be > 0, got -1".
#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/config_fields.h"
#include "core/error.h"

namespace tandem {

/// The physical range a number read from YAML must lie in, always finite on both sides (reading a number with
/// an unbounded range is a programmer's bug); `describe()` words it for error messages.
struct Bound {
  double lo, hi;
  bool lo_open = false, hi_open = false;

  static Bound closed(double lo, double hi) { return {lo, hi, false, false}; }
  /// (lo, hi]: a quantity that must be strictly above lo, e.g. a length or a time constant above 0.
  static Bound left_open(double lo, double hi) { return {lo, hi, true, false}; }
  /// [lo, hi): strictly below hi, e.g. a fraction that must stay under 1.
  static Bound right_open(double lo, double hi) { return {lo, hi, false, true}; }
  /// (lo, hi): strictly inside, e.g. an averaging weight in (0, 1).
  static Bound open(double lo, double hi) { return {lo, hi, true, true}; }
  bool admits(double v) const;
  std::string interval() const;  ///< "[lo, hi]", "(lo, hi]", ...
  std::string describe() const;  ///< "must be in [lo, hi]"
};

/// One YAML mapping read strictly; keys read are remembered so that `finish()` can reject the others.
class YamlMap {
 public:
  /// Parses `path`; unreadable files, syntax errors and a non-mapping top level are UserErrors. A file whose
  /// top level has `base: OTHER.yaml` (resolved beside it) is an overlay: OTHER is loaded (itself possibly an
  /// overlay) and every key of the overlay replaces the base's value; a key the base lacks is an error, so an
  /// overlay states only what it changes. `overrides` are `dotted.key=value` (YAML) applied last, as
  /// `--set` on the command line; messages name the file (or `--set`) each value came from.
  static YamlMap load_file(const std::string& path, const std::vector<std::string>& overrides = {});
  /// Parses `text` as if it were the file `name` (for tests and embedded defaults).
  static YamlMap from_string(const std::string& text, const std::string& name);

  /// Where a value came from: its file (or "--set KEY") and the line of its key there (0: none).
  struct Origin {
    std::string file;
    int line = 0;
  };
  /// Full key path -> the origin of its value, where that is not the root file ("" : the innermost base).
  using Origins = std::map<std::string, Origin>;

  YamlMap(YAML::Node node, std::string file, std::string prefix, std::shared_ptr<const Origins> origins = nullptr);

  bool has(const std::string& key) const;
  double number(const std::string& key, Bound bound) const;
  double number_or(const std::string& key, double fallback, Bound bound) const;
  int integer(const std::string& key, Bound bound) const;
  int integer_or(const std::string& key, int fallback, Bound bound) const;
  bool boolean(const std::string& key) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  /// A string that must be one of `choices` (any string when `choices` is empty).
  std::string text(const std::string& key, const std::vector<std::string>& choices = {}) const;
  std::string text_or(const std::string& key, const std::string& fallback,
                      const std::vector<std::string>& choices = {}) const;
  /// A flat list of numbers, each in `bound`; `size` 0 accepts any length up to 4096.
  std::vector<double> numbers(const std::string& key, std::size_t size, Bound bound) const;
  /// A list of at most `max_rows` fixed-length number rows, each number in `bound`, e.g. waypoints `[[x, y], ...]`.
  std::vector<std::vector<double>> number_rows(const std::string& key, std::size_t row_size, std::size_t max_rows,
                                               Bound bound) const;
  YamlMap map(const std::string& key) const;
  std::optional<YamlMap> map_opt(const std::string& key) const;
  /// A list of at most `max_items` mappings, e.g. a scenario's obstacles.
  std::vector<YamlMap> maps(const std::string& key, std::size_t max_items) const;

  /// Rejects every key that was not read and every duplicated key, naming the first one and its line.
  void finish() const;
  /// Throws a UserError "file:line: prefix.key <what>" located at `key` (or at the map when absent).
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  const std::string& file() const { return file_; }
  /// The mapping as YAML text (overlays merged; comments are lost).
  std::string dump() const;
  /// The file (or "--set") the value of `key` came from.
  const std::string& file_of(const std::string& key) const;
  /// The line (1-based) of `key` itself, or of the map (its first key) when the key is absent.
  int line(const std::string& key) const;

 private:
  YAML::Node get(const std::string& key) const;
  std::string full(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  /// `element` (e.g. "[2]") names a list element of `key`; errors are then located at the element.
  double to_number(const YAML::Node& n, const std::string& key, Bound bound, const std::string& element = "") const;

  YAML::Node node_;
  std::string file_, prefix_;
  std::shared_ptr<const Origins> origins_;
  mutable std::set<std::string> used_;
};

/// Fails at `hi_key` unless lo <= hi (two fields that form an interval).
void require_order(const YamlMap& m, const std::string& lo_key, double lo, const std::string& hi_key, double hi);

/// Reads a list of exactly N numbers, each inside `bound`, into `out`.
template <std::size_t N>
void read_array(const YamlMap& m, const std::string& key, double (&out)[N], Bound bound) {
  const auto v = m.numbers(key, N, bound);
  for (std::size_t k = 0; k < N; ++k) out[k] = v[k];
}

/// Reads a [lo, hi] range inside `bound`, lo <= hi.
void read_range(const YamlMap& m, const std::string& key, double (&out)[2], Bound bound);

/// Reads the enum value that `key` spells, one of `names` (another spelling is a UserError listing them).
template <class Enum, std::size_t N>
Enum read_choice(const YamlMap& m, const std::string& key, const ChoiceNames<Enum, N>& names) {
  std::vector<std::string> spelt;
  for (const auto& [value, name] : names) spelt.emplace_back(name);
  const std::string text = m.text(key, spelt);
  const std::optional<Enum> value = choice_value(names, text);
  TANDEM_CHECK(value.has_value(), "read_choice: '" + text + "' passed text() but is none of the choices of " + key);
  return *value;
}

}  // namespace tandem
