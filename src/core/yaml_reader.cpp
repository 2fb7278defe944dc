#include "core/yaml_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.h"

namespace tandem {

namespace {
std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}
}  // namespace

bool Bound::admits(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo && (lo_open ? v <= *lo : v < *lo)) return false;
  if (hi && (hi_open ? v >= *hi : v > *hi)) return false;
  return true;
}

std::string Bound::describe() const {
  if (lo && hi) return fmt::format("must be in {}{}, {}{}", lo_open ? "(" : "[", *lo, *hi, hi_open ? ")" : "]");
  if (lo) return fmt::format("must be {} {}", lo_open ? ">" : ">=", *lo);
  if (hi) return fmt::format("must be {} {}", hi_open ? "<" : "<=", *hi);
  return "must be a finite number";
}

YamlMap YamlMap::load_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UserError(fmt::format("{}: cannot open file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return from_string(ss.str(), path);
}

YamlMap YamlMap::from_string(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw UserError(fmt::format("{}:{}: YAML syntax error: {}", name, e.mark.line + 1, e.msg));
  }
  if (!root.IsMap()) throw UserError(fmt::format("{}:1: the top level must be a mapping of keys", name));
  return YamlMap(root, name, "");
}

YamlMap::YamlMap(YAML::Node node, std::string file, std::string prefix)
    : node_(std::move(node)), file_(std::move(file)), prefix_(std::move(prefix)) {}

YAML::Node YamlMap::get(const std::string& key) const {
  const YAML::Node& cnode = node_;
  used_.insert(key);
  return cnode[key];
}

bool YamlMap::has(const std::string& key) const {
  const YAML::Node& cnode = node_;
  return static_cast<bool>(cnode[key]);
}

int YamlMap::line(const std::string& key) const {
  // The key's own line: an empty value's node is marked at the next token (the next key, or past the end),
  // and a block value starts on the line after its key.
  const YAML::Node& cnode = node_;
  for (auto it = cnode.begin(); it != cnode.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key && it->first.Mark().line >= 0)
      return it->first.Mark().line + 1;
  return node_.Mark().line >= 0 ? node_.Mark().line + 1 : 1;
}

void YamlMap::fail(const std::string& key, const std::string& what) const {
  throw UserError(fmt::format("{}:{}: {} {}", file_, line(key), full(key), what));
}

double YamlMap::to_number(const YAML::Node& n, const std::string& key, Bound bound,
                          const std::string& element) const {
  // A list element is located at its own line and named with its index, e.g. "waypoints[1][0]".
  const auto bad = [&](const std::string& what) {
    if (element.empty()) fail(key, what);
    const int at = n.Mark().line >= 0 ? n.Mark().line + 1 : line(key);
    throw UserError(fmt::format("{}:{}: {}{} {}", file_, at, full(key), element, what));
  };
  if (!n.IsScalar()) bad(fmt::format("must be a number, got {}", scalar_text(n)));
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    bad(fmt::format("must be a number, got {}", scalar_text(n)));
  }
  if (!bound.admits(v)) bad(fmt::format("{}, got {}", bound.describe(), n.Scalar()));
  return v;
}

double YamlMap::number(const std::string& key, Bound bound) const {
  const YAML::Node n = get(key);
  if (!n) fail(key, "is required but missing");
  return to_number(n, key, bound);
}

double YamlMap::number_or(const std::string& key, double fallback, Bound bound) const {
  return has(key) ? number(key, bound) : (used_.insert(key), fallback);
}

int YamlMap::integer(const std::string& key, Bound bound) const {
  const YAML::Node n = get(key);
  if (!n) fail(key, "is required but missing");
  if (!n.IsScalar()) fail(key, fmt::format("must be an integer, got {}", scalar_text(n)));
  long long v = 0;
  try {
    v = n.as<long long>();
  } catch (const YAML::Exception&) {
    fail(key, fmt::format("must be an integer, got {}", scalar_text(n)));
  }
  if (v > std::numeric_limits<int>::max() || v < std::numeric_limits<int>::min())
    fail(key, fmt::format("must be an integer in [{}, {}], got {}", std::numeric_limits<int>::min(),
                          std::numeric_limits<int>::max(), n.Scalar()));
  if (!bound.admits(static_cast<double>(v))) fail(key, fmt::format("{}, got {}", bound.describe(), n.Scalar()));
  return static_cast<int>(v);
}

int YamlMap::integer_or(const std::string& key, int fallback, Bound bound) const {
  return has(key) ? integer(key, bound) : (used_.insert(key), fallback);
}

bool YamlMap::boolean(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n) fail(key, "is required but missing");
  bool v = false;
  if (!n.IsScalar()) fail(key, fmt::format("must be true or false, got {}", scalar_text(n)));
  try {
    v = n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, fmt::format("must be true or false, got {}", scalar_text(n)));
  }
  return v;
}

bool YamlMap::boolean_or(const std::string& key, bool fallback) const {
  return has(key) ? boolean(key) : (used_.insert(key), fallback);
}

std::string YamlMap::text(const std::string& key, const std::vector<std::string>& choices) const {
  const YAML::Node n = get(key);
  if (!n) fail(key, "is required but missing");
  if (!n.IsScalar()) fail(key, fmt::format("must be a string, got {}", scalar_text(n)));
  const std::string v = n.Scalar();
  if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end())
    fail(key, fmt::format("must be one of [{}], got '{}'", fmt::join(choices, ", "), v));
  return v;
}

std::string YamlMap::text_or(const std::string& key, const std::string& fallback,
                             const std::vector<std::string>& choices) const {
  return has(key) ? text(key, choices) : (used_.insert(key), fallback);
}

std::vector<double> YamlMap::numbers(const std::string& key, std::size_t size, Bound bound) const {
  const YAML::Node n = get(key);
  if (!n) fail(key, "is required but missing");
  if (!n.IsSequence()) fail(key, fmt::format("must be a list of numbers, got {}", scalar_text(n)));
  if (size != 0 && n.size() != size) fail(key, fmt::format("must have {} numbers, got {}", size, n.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(to_number(n[i], key, bound, fmt::format("[{}]", i)));
  return out;
}

std::vector<std::vector<double>> YamlMap::number_rows(const std::string& key, std::size_t row_size) const {
  const YAML::Node n = get(key);
  if (!n) fail(key, "is required but missing");
  if (!n.IsSequence()) fail(key, fmt::format("must be a list of [{}-number] rows, got {}", row_size, scalar_text(n)));
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node r = n[i];
    if (!r.IsSequence() || r.size() != row_size)
      throw UserError(fmt::format("{}:{}: {}[{}] must be a list of {} numbers, got {}", file_,
                                  r.Mark().line + 1, full(key), i, row_size, scalar_text(r)));
    std::vector<double> row;
    for (std::size_t j = 0; j < row_size; ++j)
      row.push_back(to_number(r[j], key, Bound::any(), fmt::format("[{}][{}]", i, j)));
    rows.push_back(std::move(row));
  }
  return rows;
}

YamlMap YamlMap::map(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n) fail(key, "is required but missing");
  if (!n.IsMap()) fail(key, fmt::format("must be a mapping of keys, got {}", scalar_text(n)));
  return YamlMap(n, file_, full(key));
}

std::optional<YamlMap> YamlMap::map_opt(const std::string& key) const {
  if (!has(key)) {
    used_.insert(key);
    return std::nullopt;
  }
  return map(key);
}

std::vector<YamlMap> YamlMap::maps(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n) fail(key, "is required but missing");
  if (n.IsNull()) return {};
  if (!n.IsSequence()) fail(key, fmt::format("must be a list of mappings, got {}", scalar_text(n)));
  std::vector<YamlMap> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap())
      throw UserError(fmt::format("{}:{}: {}[{}] must be a mapping, got {}", file_, n[i].Mark().line + 1,
                                  full(key), i, scalar_text(n[i])));
    out.emplace_back(n[i], file_, fmt::format("{}[{}]", full(key), i));
  }
  return out;
}

void YamlMap::finish() const {
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (!seen.insert(k).second)
      throw UserError(fmt::format("{}:{}: duplicate key '{}'", file_, it->first.Mark().line + 1, full(k)));
    if (!used_.count(k))
      throw UserError(fmt::format("{}:{}: unknown key '{}'{}", file_, it->first.Mark().line + 1, full(k),
                                  prefix_.empty() ? "" : " (in " + prefix_ + ")"));
  }
}

}  // namespace tandem
