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

namespace tandem {

/// An interval a number read from YAML must lie in; `describe()` words it for error messages.
struct Bound {
  std::optional<double> lo, hi;
  bool lo_open = false, hi_open = false;

  static Bound any() { return {}; }
  static Bound positive() { return {0.0, std::nullopt, true, false}; }
  static Bound non_negative() { return {0.0, std::nullopt, false, false}; }
  static Bound at_least(double lo) { return {lo, std::nullopt, false, false}; }
  static Bound closed(double lo, double hi) { return {lo, hi, false, false}; }
  bool admits(double v) const;
  std::string describe() const;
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
  double number(const std::string& key, Bound bound = Bound::any()) const;
  double number_or(const std::string& key, double fallback, Bound bound = Bound::any()) const;
  int integer(const std::string& key, Bound bound = Bound::any()) const;
  int integer_or(const std::string& key, int fallback, Bound bound = Bound::any()) const;
  bool boolean(const std::string& key) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  /// A string that must be one of `choices` (any string when `choices` is empty).
  std::string text(const std::string& key, const std::vector<std::string>& choices = {}) const;
  std::string text_or(const std::string& key, const std::string& fallback,
                      const std::vector<std::string>& choices = {}) const;
  /// A flat list of numbers; `size` 0 accepts any length.
  std::vector<double> numbers(const std::string& key, std::size_t size = 0,
                              Bound bound = Bound::any()) const;
  /// A list of fixed-length number rows, e.g. waypoints `[[x, y], ...]`.
  std::vector<std::vector<double>> number_rows(const std::string& key, std::size_t row_size) const;
  YamlMap map(const std::string& key) const;
  std::optional<YamlMap> map_opt(const std::string& key) const;
  /// A list of mappings, e.g. a scenario's obstacles.
  std::vector<YamlMap> maps(const std::string& key) const;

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

}  // namespace tandem
