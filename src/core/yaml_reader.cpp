#include "core/yaml_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/io.h"
#include "core/text.h"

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
  if (lo_open ? v <= lo : v < lo) return false;
  if (hi_open ? v >= hi : v > hi) return false;
  return true;
}

std::string Bound::interval() const {
  return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
}

std::string Bound::describe() const { return "must be in " + interval(); }

namespace {

/// The longest list of numbers read at once (the config's longest lists hold a few entries).
constexpr std::size_t kMaxListLength = 4096;

/// Overlays deeper than this are taken for a cycle of `base:` references.
constexpr int kMaxOverlayDepth = 8;

YAML::Node parse_root(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw UserError(fmt::format("{}:{}: YAML syntax error: {}", name, e.mark.line + 1, e.msg));
  }
  if (!root.IsMap()) throw UserError(fmt::format("{}:1: the top level must be a mapping of keys", name));
  return root;
}

/// The text of the YAML file at `path`; a raw NUL byte in UTF-8 text (which no YAML text holds, and which yaml-cpp
/// would read as a line break) is refused, naming its line: a binary file given for a config.
std::string read_text(const std::string& path) {
  std::string text = read_user_file(path, kYamlFile);
  // UTF-16 and UTF-32 (YAML allows them, with a byte order mark; yaml-cpp converts them) hold NUL bytes.
  const bool wide = text.rfind("\xFF\xFE", 0) == 0 || text.rfind("\xFE\xFF", 0) == 0 ||
                    text.rfind(std::string("\0\0\xFE\xFF", 4), 0) == 0;
  if (const std::size_t nul = text.find('\0'); !wide && nul != std::string::npos) {
    const auto line = std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n') + 1;
    const std::size_t bol = text.rfind('\n', nul);
    throw UserError(fmt::format("{}:{}: a NUL byte at column {} (YAML text holds none: is this a binary file?)", path,
                                line, bol == std::string::npos ? nul + 1 : nul - bol));
  }
  return text;
}

std::string join_key(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

/// Writes every key of `over` into `base` (maps recursively), recording where each replaced value came from.
void merge_into(YAML::Node base, const YAML::Node& over, const std::string& prefix, const std::string& file,
                YamlMap::Origins& origins) {
  for (auto it = over.begin(); it != over.end(); ++it) {
    const std::string k = it->first.Scalar();
    const std::string path = join_key(prefix, k);
    if (prefix.empty() && k == "base") continue;
    YAML::Node target = base[k];
    if (!target)
      throw UserError(fmt::format("{}:{}: overlay key '{}' is not in its base (an overlay only changes keys)", file,
                                  it->first.Mark().line + 1, path));
    if (target.IsMap() && it->second.IsMap()) {
      merge_into(target, it->second, path, file, origins);
    } else {
      base[k] = it->second;
      origins[path] = {file, it->first.Mark().line + 1};
    }
  }
}

YAML::Node load_with_bases(const std::string& path, int depth, std::string& root_file, YamlMap::Origins& origins) {
  if (depth > kMaxOverlayDepth)
    throw UserError(fmt::format("{}: more than {} nested `base:` overlays (a cycle?)", path, kMaxOverlayDepth));
  YAML::Node node = parse_root(read_text(path), path);
  const YAML::Node base_key = node["base"];
  if (!base_key) {
    root_file = path;
    return node;
  }
  if (!base_key.IsScalar() || base_key.Scalar().empty())
    throw UserError(fmt::format("{}:{}: base must name a config file", path, base_key.Mark().line + 1));
  const std::filesystem::path base_path = std::filesystem::path(path).parent_path() / base_key.Scalar();
  if (const std::string problem = user_file_problem(base_path.string(), kYamlFile); !problem.empty())
    throw UserError(
        fmt::format("{}:{}: base: cannot read '{}': {}", path, base_key.Mark().line + 1, base_path.string(), problem));
  YAML::Node base = load_with_bases(base_path.string(), depth + 1, root_file, origins);
  merge_into(base, node, "", path, origins);
  return base;
}

/// Applies one `dotted.key=value` override to `root`; the key must exist.
void apply_override(YAML::Node root, const std::string& assignment, YamlMap::Origins& origins) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UserError(fmt::format("--set: expected key=value, got '{}'", assignment));
  const std::string key = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw UserError(fmt::format("--set {}: value is not YAML: {}", key, e.msg));
  }
  std::vector<YAML::Node> chain{root};
  std::string part;
  std::stringstream ss(key);
  std::vector<std::string> parts;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const YAML::Node& cur = chain.back();
    if (!cur.IsMap() || !cur[parts[i]])
      throw UserError(fmt::format("--set: unknown key '{}' (no '{}' there)", key, parts[i]));
    if (i + 1 == parts.size()) {
      YAML::Node parent = chain.back();
      parent[parts[i]] = value;
    } else {
      chain.push_back(cur[parts[i]]);
    }
  }
  origins[key] = {"--set " + key, 0};
}

}  // namespace

YamlMap YamlMap::load_file(const std::string& path, const std::vector<std::string>& overrides) {
  auto origins = std::make_shared<Origins>();
  std::string root_file;
  YAML::Node root = load_with_bases(path, 0, root_file, *origins);
  for (const std::string& o : overrides) apply_override(root, o, *origins);
  // Messages name the overlay file for the values it set, the innermost base file (origin "") for the rest.
  if (root_file != path) (*origins)[""] = {root_file, 0};
  return YamlMap(root, path, "", origins);
}

YamlMap YamlMap::from_string(const std::string& text, const std::string& name) {
  return YamlMap(parse_root(text, name), name, "");
}

YamlMap::YamlMap(YAML::Node node, std::string file, std::string prefix, std::shared_ptr<const Origins> origins)
    : node_(std::move(node)), file_(std::move(file)), prefix_(std::move(prefix)), origins_(std::move(origins)) {}

std::string YamlMap::dump() const {
  YAML::Emitter out;
  out << node_;
  return out.c_str();
}

const std::string& YamlMap::file_of(const std::string& key) const {
  if (!origins_) return file_;
  std::string path = full(key);
  while (true) {
    const auto it = origins_->find(path);
    if (it != origins_->end()) return it->second.file;
    if (path.empty()) return file_;
    const auto dot = path.rfind('.');
    path.resize(dot == std::string::npos ? 0 : dot);
  }
}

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
  if (origins_) {
    const auto o = origins_->find(full(key));
    if (o != origins_->end()) return o->second.line;
  }
  const YAML::Node& cnode = node_;
  for (auto it = cnode.begin(); it != cnode.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key && it->first.Mark().line >= 0)
      return it->first.Mark().line + 1;
  return node_.Mark().line >= 0 ? node_.Mark().line + 1 : 1;
}

void YamlMap::fail(const std::string& key, const std::string& what) const {
  throw UserError(fmt::format("{}:{}: {} {}", file_of(key), line(key), full(key), what));
}

double YamlMap::to_number(const YAML::Node& n, const std::string& key, Bound bound, const std::string& element) const {
  // A list element is located at its own line and named with its index, e.g. "waypoints[1][0]".
  const auto bad = [&](const std::string& what) {
    if (element.empty()) fail(key, what);
    const int at = n.Mark().line >= 0 ? n.Mark().line + 1 : line(key);
    throw UserError(fmt::format("{}:{}: {}{} {}", file_of(key), at, full(key), element, what));
  };
  if (!std::isfinite(bound.lo) || !std::isfinite(bound.hi) || bound.lo > bound.hi)
    panic(fmt::format("{} is read without a finite physical range ({})", full(key), bound.describe()));
  if (!n.IsScalar()) bad(fmt::format("must be a number, got {}", scalar_text(n)));
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    bad(fmt::format("must be a number, got {}", scalar_text(n)));
  }
  if (!std::isfinite(v)) bad(fmt::format("must be a finite number in {}, got {}", bound.interval(), n.Scalar()));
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
  if (const std::string problem = text_problem(v); !problem.empty()) fail(key, problem);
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
  if (n.size() > kMaxListLength)
    fail(key, fmt::format("must have at most {} numbers, got {}", kMaxListLength, n.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(to_number(n[i], key, bound, fmt::format("[{}]", i)));
  return out;
}

std::vector<std::vector<double>> YamlMap::number_rows(const std::string& key, std::size_t row_size,
                                                      std::size_t max_rows, Bound bound) const {
  const YAML::Node n = get(key);
  if (!n) fail(key, "is required but missing");
  if (!n.IsSequence()) fail(key, fmt::format("must be a list of [{}-number] rows, got {}", row_size, scalar_text(n)));
  if (n.size() > max_rows) fail(key, fmt::format("must have at most {} rows, got {}", max_rows, n.size()));
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node r = n[i];
    if (!r.IsSequence() || r.size() != row_size)
      throw UserError(fmt::format("{}:{}: {}[{}] must be a list of {} numbers, got {}", file_of(key), r.Mark().line + 1,
                                  full(key), i, row_size, scalar_text(r)));
    std::vector<double> row;
    for (std::size_t j = 0; j < row_size; ++j)
      row.push_back(to_number(r[j], key, bound, fmt::format("[{}][{}]", i, j)));
    rows.push_back(std::move(row));
  }
  return rows;
}

YamlMap YamlMap::map(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n) fail(key, "is required but missing");
  if (!n.IsMap()) fail(key, fmt::format("must be a mapping of keys, got {}", scalar_text(n)));
  return YamlMap(n, file_, full(key), origins_);
}

std::optional<YamlMap> YamlMap::map_opt(const std::string& key) const {
  if (!has(key)) {
    used_.insert(key);
    return std::nullopt;
  }
  return map(key);
}

std::vector<YamlMap> YamlMap::maps(const std::string& key, std::size_t max_items) const {
  const YAML::Node n = get(key);
  if (!n) fail(key, "is required but missing");
  if (n.IsNull()) return {};
  if (!n.IsSequence()) fail(key, fmt::format("must be a list of mappings, got {}", scalar_text(n)));
  if (n.size() > max_items) fail(key, fmt::format("must have at most {} entries, got {}", max_items, n.size()));
  std::vector<YamlMap> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap())
      throw UserError(fmt::format("{}:{}: {}[{}] must be a mapping, got {}", file_of(key), n[i].Mark().line + 1,
                                  full(key), i, scalar_text(n[i])));
    out.emplace_back(n[i], file_, fmt::format("{}[{}]", full(key), i), origins_);
  }
  return out;
}

void YamlMap::finish() const {
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (!seen.insert(k).second)
      throw UserError(fmt::format("{}:{}: duplicate key '{}'", file_of(k), it->first.Mark().line + 1, full(k)));
    if (!used_.count(k))
      throw UserError(fmt::format("{}:{}: unknown key '{}'{}", file_of(k), it->first.Mark().line + 1, full(k),
                                  prefix_.empty() ? "" : " (in " + prefix_ + ")"));
  }
}

void require_order(const YamlMap& m, const std::string& lo_key, double lo, const std::string& hi_key, double hi) {
  if (lo > hi) m.fail(hi_key, fmt::format("must be >= {} ({}), got {}", lo_key, lo, hi));
}

void read_range(const YamlMap& m, const std::string& key, double (&out)[2], Bound bound) {
  read_array(m, key, out, bound);
  if (out[0] > out[1]) m.fail(key, fmt::format("must be [lo, hi] with lo <= hi, got [{}, {}]", out[0], out[1]));
}

}  // namespace tandem
