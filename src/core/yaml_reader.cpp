#include "core/yaml_reader.h"

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/io.h"
#include "core/text.h"

namespace tandem {

namespace {
/// "file:line", or the file alone for a --set (its lines are those of the value's text) or without a line.
std::string located(const std::string& file, int line) {
  if (line <= 0 || file.rfind("--set ", 0) == 0) return file;
  return fmt::format("{}:{}", file, line);
}

std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}
/// Why the scalar `n` cannot be read as a value of YAML type `type` ("int", "float" or "bool"), or "" when it
/// can: a quoted or otherwise tagged scalar is a string, and numbers are decimal (no 0x or 0o prefix, no
/// leading zero, which YAML 1.1 and yaml-cpp read as octal).
std::string plain_problem(const YAML::Node& n, const std::string& type) {
  const std::string& tag = n.Tag();
  if (tag != "?" && tag != "tag:yaml.org,2002:" + type) {
    if (tag == "!") return fmt::format("got the quoted string '{}' (a quoted scalar is a string)", n.Scalar());
    return fmt::format("got '{}' tagged {}", n.Scalar(), tag);
  }
  if (type == "bool") return "";
  const std::string& t = n.Scalar();
  const std::size_t at = !t.empty() && (t[0] == '+' || t[0] == '-') ? 1 : 0;
  if (t.size() > at + 1 && t[at] == '0' && std::string("0123456789xXoObB_").find(t[at + 1]) != std::string::npos)
    return fmt::format("got '{}' (write numbers in decimal: a leading 0 reads as octal, 0x as hex)", t);
  return "";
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
constexpr int kMaxOverlayDepth = 16;

/// The most nodes a file may hold with its aliases expanded (the largest scenario holds about 10^5): more is an
/// alias bomb, which every later walk of the tree (merging, dumping the resolved config) would expand.
constexpr long kMaxExpandedNodes = 2000000;

/// The deepest nesting of lists and mappings a file may hold with its aliases expanded (the deepest file of
/// configs/ nests 6 levels): an alias chain (`- &a1 [*a0]`, `- &a2 [*a1]`, ...) nests without bound in few lines,
/// and every later walk of the tree recurses once per level.
constexpr int kMaxNesting = 64;

/// The state of one check_tree walk: the file's name, the nodes seen so far and the dotted key path of the node
/// being walked, grown and cut in place so that a deep tree costs no copy per node.
struct TreeWalk {
  const std::string& name;
  long nodes = 0;
  std::string path;
};

/// Walks `n` as its aliases expand: refuses a key given twice in one mapping (YAML leaves duplicates to the
/// application; yaml-cpp would silently read the first), more than kMaxExpandedNodes nodes and nesting deeper
/// than kMaxNesting.
void check_tree(const YAML::Node& n, TreeWalk& w, int depth) {
  if (++w.nodes > kMaxExpandedNodes)
    throw UserError(fmt::format("{}:{}: more than {} YAML nodes with aliases expanded (an alias bomb?)", w.name,
                                n.Mark().line + 1, kMaxExpandedNodes));
  if (!n.IsSequence() && !n.IsMap()) return;
  if (depth >= kMaxNesting)
    throw UserError(fmt::format("{}:{}: lists and mappings nested more than {} levels deep with aliases expanded",
                                w.name, n.Mark().line + 1, kMaxNesting));
  const std::size_t at = w.path.size();
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      fmt::format_to(std::back_inserter(w.path), "[{}]", i);
      check_tree(n[i], w, depth + 1);
      w.path.resize(at);
    }
    return;
  }
  std::set<std::string> seen;
  for (auto it = n.begin(); it != n.end(); ++it) {
    if (!it->first.IsScalar())
      throw UserError(fmt::format("{}:{}: a key of {} is {}, not a name", w.name, it->first.Mark().line + 1,
                                  at == 0 ? "the top level" : "'" + w.path + "'", scalar_text(it->first)));
    const std::string& k = it->first.Scalar();
    if (at > 0) w.path += '.';
    w.path += k;
    if (!seen.insert(k).second)
      throw UserError(fmt::format("{}:{}: duplicate key '{}'", w.name, it->first.Mark().line + 1, w.path));
    check_tree(it->second, w, depth + 1);
    w.path.resize(at);
  }
}

/// check_tree from the root `n` of the file or --set `name`, whose key path is `path`.
void check_tree(const YAML::Node& n, const std::string& name, const std::string& path) {
  TreeWalk w{name, 0, path};
  check_tree(n, w, 0);
}

/// The message for a yaml-cpp parse error: its own guard against deep nesting (500 levels) says "bad file".
std::string parse_problem(const YAML::Exception& e) {
  if (dynamic_cast<const YAML::DeepRecursion*>(&e) != nullptr)
    return "lists and mappings nested too deep for the parser";
  return e.msg;
}

YAML::Node parse_root(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw UserError(fmt::format("{}:{}: YAML syntax error: {}", name, e.mark.line + 1, parse_problem(e)));
  }
  if (!root.IsMap()) throw UserError(fmt::format("{}:1: the top level must be a mapping of keys", name));
  check_tree(root, name, "");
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

/// Applies one `dotted.key=value` override to `root`: the key must name an existing value (not a whole section)
/// by its dot-separated names, and may be set once per command line. Every error names the --set.
void apply_override(YAML::Node root, const std::string& assignment, YamlMap::Origins& origins) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UserError(fmt::format("--set: expected KEY=VALUE, got '{}'", assignment));
  const std::string key = assignment.substr(0, eq);
  std::vector<std::string> parts;
  for (std::size_t from = 0;;) {
    const auto dot = key.find('.', from);
    parts.push_back(key.substr(from, dot == std::string::npos ? std::string::npos : dot - from));
    if (dot == std::string::npos) break;
    from = dot + 1;
  }
  for (const std::string& p : parts)
    if (p.empty() || p.find_first_of(" \t\n\r\"'") != std::string::npos)
      throw UserError(
          fmt::format("--set {}: KEY must be dot-separated names (e.g. system.L), got '{}'", assignment, key));
  const std::string source = "--set " + key;
  if (origins.count(key) && origins.at(key).file == source)
    throw UserError(fmt::format("--set {}: {} is set twice on the command line (give each key once)", assignment, key));
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw UserError(fmt::format("--set {}: value is not YAML: {}", key, parse_problem(e)));
  }
  check_tree(value, source, key);
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const YAML::Node& cur = chain.back();
    if (!cur.IsMap() || !cur[parts[i]])
      throw UserError(fmt::format("--set: unknown key '{}' (no '{}' there)", key, parts[i]));
    if (i + 1 == parts.size()) {
      if (cur[parts[i]].IsMap())
        throw UserError(
            fmt::format("--set {}: {} is a section, not a value: set its keys one by one (--set {}.KEY=...)",
                        assignment, key, key));
      YAML::Node parent = chain.back();
      parent[parts[i]] = value;
    } else {
      chain.push_back(cur[parts[i]]);
    }
  }
  origins[key] = {source, 0};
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
  throw UserError(fmt::format("{}: {} {}", located(file_of(key), line(key)), full(key), what));
}

double YamlMap::to_number(const YAML::Node& n, const std::string& key, Bound bound, const std::string& element) const {
  // A list element is located at its own line and named with its index, e.g. "waypoints[1][0]".
  const auto bad = [&](const std::string& what) {
    if (element.empty()) fail(key, what);
    const int at = n.Mark().line >= 0 ? n.Mark().line + 1 : line(key);
    throw UserError(fmt::format("{}: {}{} {}", located(file_of(key), at), full(key), element, what));
  };
  if (!std::isfinite(bound.lo) || !std::isfinite(bound.hi) || bound.lo > bound.hi)
    panic(fmt::format("{} is read without a finite physical range ({})", full(key), bound.describe()));
  if (!n.IsScalar()) bad(fmt::format("must be a number, got {}", scalar_text(n)));
  if (const std::string why = plain_problem(n, "float"); !why.empty()) bad("must be a number, " + why);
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
  if (const std::string why = plain_problem(n, "int"); !why.empty()) fail(key, "must be an integer, " + why);
  long long v = 0;
  try {
    v = n.as<long long>();
  } catch (const YAML::Exception&) {
    fail(key, fmt::format("must be an integer, got {}", scalar_text(n)));
  }
  constexpr long long kIntMin = std::numeric_limits<int>::min(), kIntMax = std::numeric_limits<int>::max();
  if (v > kIntMax || v < kIntMin)  // named by the key's own range where that lies within int's
    fail(key, bound.lo >= kIntMin && bound.hi <= kIntMax
                  ? fmt::format("{}, got {}", bound.describe(), n.Scalar())
                  : fmt::format("must be an integer in [{}, {}], got {}", kIntMin, kIntMax, n.Scalar()));
  if (!bound.admits(static_cast<double>(v))) fail(key, fmt::format("{}, got {}", bound.describe(), n.Scalar()));
  return static_cast<int>(v);
}

int YamlMap::integer_or(const std::string& key, int fallback, Bound bound) const {
  return has(key) ? integer(key, bound) : (used_.insert(key), fallback);
}

bool YamlMap::boolean(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n) fail(key, "is required but missing");
  if (!n.IsScalar()) fail(key, fmt::format("must be true or false, got {}", scalar_text(n)));
  if (const std::string why = plain_problem(n, "bool"); !why.empty()) fail(key, "must be true or false, " + why);
  // YAML 1.2's booleans only: yaml-cpp also reads YAML 1.1's yes/no/on/off/y/n, which are strings in YAML 1.2.
  const std::string& t = n.Scalar();
  if (t == "true" || t == "True" || t == "TRUE") return true;
  if (t == "false" || t == "False" || t == "FALSE") return false;
  fail(key, fmt::format("must be true or false, got {}", scalar_text(n)));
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
      throw UserError(fmt::format("{}: {}[{}] must be a list of {} numbers, got {}",
                                  located(file_of(key), r.Mark().line + 1), full(key), i, row_size, scalar_text(r)));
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
      throw UserError(fmt::format("{}: {}[{}] must be a mapping, got {}", located(file_of(key), n[i].Mark().line + 1),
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
      throw UserError(fmt::format("{}: duplicate key '{}'", located(file_of(k), it->first.Mark().line + 1), full(k)));
    if (!used_.count(k))
      throw UserError(fmt::format("{}: unknown key '{}'{}", located(file_of(k), line(k)), full(k),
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
