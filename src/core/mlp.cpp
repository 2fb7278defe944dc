#include "core/mlp.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string_view>

#include "core/digest.h"
#include "core/error.h"
#include "core/io.h"

namespace tandem {

namespace {
constexpr char kMagic[8] = {'T', 'A', 'N', 'D', 'E', 'M', 'L', 'P'};
constexpr std::int32_t kVersion = 1;

void write_i32(std::ostream& f, std::int32_t v) { f.write(reinterpret_cast<const char*>(&v), sizeof v); }
void write_floats(std::ostream& f, const float* p, Eigen::Index n) {
  f.write(reinterpret_cast<const char*>(p), static_cast<std::streamsize>(sizeof(float) * n));
}

std::string where(const std::string& path) { return "frozen policy '" + path + "'"; }

/// Reads the fields of a payload in memory; running out of bytes is a UserError naming the field.
struct Reader {
  std::string_view bytes;
  std::string where;
  std::size_t pos = 0;
  void need(std::size_t n, const char* what) const {
    if (bytes.size() - pos < n) throw UserError(fmt::format("{} is truncated at {}", where, what));
  }
  void raw(void* dst, std::size_t n, const char* what) {
    need(n, what);
    if (n == 0) return;  // an empty field: an empty Eigen vector's data() is null, which memcpy must not get
    std::memcpy(dst, bytes.data() + pos, n);
    pos += n;
  }
  std::int32_t i32(const char* what) {
    std::int32_t v = 0;
    raw(&v, sizeof v, what);
    return v;
  }
  void floats(float* p, Eigen::Index n, const char* what) { raw(p, sizeof(float) * static_cast<std::size_t>(n), what); }
  int size(const char* what, int max) {
    const std::int32_t v = i32(what);
    if (v < 0 || v > max) throw UserError(fmt::format("{}: {} = {} is out of range [0, {}]", where, what, v, max));
    return v;
  }
  Eigen::VectorXf vector(const char* what) {
    const int n = size(what, 1 << 16);
    need(sizeof(float) * static_cast<std::size_t>(n), what);
    Eigen::VectorXf v(n);
    floats(v.data(), v.size(), what);
    return v;
  }
};

/// The first non-finite entry of `v` as " (entry i is nan)", or "" when all are finite.
template <class M>
std::string first_non_finite(const M& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v.data()[i])) return fmt::format(" (entry {} is {})", i, v.data()[i]);
  return "";
}

/// What in `p` is not a usable finite value (a NaN or infinite weight, normaliser entry, clip or action bound,
/// a clip that is not positive, an action range with low above high), or "" when nothing is.
std::string bad_values(const MlpPolicy& p) {
  const auto check = [](const auto& v, const std::string& what) {
    const std::string at = first_non_finite(v);
    return at.empty() ? std::string() : what + " holds a non-finite value" + at;
  };
  for (std::size_t k = 0; k < p.weights.size(); ++k) {
    if (auto b = check(p.weights[k], fmt::format("layer {}'s weights", k)); !b.empty()) return b;
    if (auto b = check(p.biases[k], fmt::format("layer {}'s biases", k)); !b.empty()) return b;
  }
  if (auto b = check(p.obs_mean, "obs_mean"); !b.empty()) return b;
  if (auto b = check(p.obs_denom, "obs_denom"); !b.empty()) return b;
  if (!std::isfinite(p.obs_clip) || p.obs_clip <= 0.0f)
    return fmt::format("obs_clip must be a finite number > 0, got {}", p.obs_clip);
  if (auto b = check(p.action_low, "action_low"); !b.empty()) return b;
  if (auto b = check(p.action_high, "action_high"); !b.empty()) return b;
  for (Eigen::Index j = 0; j < p.action_low.size(); ++j)
    if (p.action_low[j] > p.action_high[j])
      return fmt::format("action {} has low {} above high {}", j, p.action_low[j], p.action_high[j]);
  return "";
}

/// The policy in `payload` (magic, version, fields; nothing after the last layer), checked.
MlpPolicy parse(std::string_view payload, const std::string& path) {
  Reader r{payload, where(path)};
  char magic[8] = {};
  r.raw(magic, sizeof magic, "magic");
  if (std::memcmp(magic, kMagic, sizeof magic) != 0)
    throw UserError(r.where + " is not a frozen tandem policy (bad magic)");
  const std::int32_t version = r.i32("version");
  if (version != kVersion) throw UserError(fmt::format("{}: version {} is not {}", r.where, version, kVersion));
  MlpPolicy p;
  p.layout_id.resize(r.size("layout_id length", 1024));
  r.raw(p.layout_id.data(), p.layout_id.size(), "layout_id");
  const int act = r.size("activation", 2);
  p.activation = static_cast<MlpPolicy::Activation>(act);
  p.obs_mean = r.vector("obs_mean");
  p.obs_denom = r.vector("obs_denom");
  r.floats(&p.obs_clip, 1, "obs_clip");
  p.action_low = r.vector("action_low");
  p.action_high = r.vector("action_high");
  const int layers = r.size("layers", 64);
  for (int k = 0; k < layers; ++k) {
    const int rows = r.size("rows", 1 << 16), cols = r.size("cols", 1 << 16);
    r.need(sizeof(float) * static_cast<std::size_t>(rows) * (static_cast<std::size_t>(cols) + 1), "weights");
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> w(rows, cols);
    r.floats(w.data(), w.size(), "weights");
    p.weights.emplace_back(w);
    Eigen::VectorXf b(rows);
    r.floats(b.data(), b.size(), "biases");
    p.biases.push_back(b);
  }
  if (r.pos != payload.size())
    throw UserError(fmt::format("{} is corrupt: {} stray bytes after the last layer", r.where, payload.size() - r.pos));
  const std::string bad = p.inconsistency();
  if (!bad.empty()) throw UserError(r.where + ": " + bad);
  const std::string value = bad_values(p);
  if (!value.empty()) throw UserError(r.where + ": " + value);
  return p;
}

/// The payload of the file bytes `bytes` of `path`, its digest checked; with `undigested_ok`, also that of a file
/// written before digests (a complete payload without a trailer). Anything else is a UserError.
std::string_view checked_payload(std::string_view bytes, const std::string& path, bool undigested_ok) {
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw UserError(where(path) + " is not a frozen tandem policy (bad magic)");
  if (const auto payload = verified_payload(bytes, where(path))) return *payload;
  try {
    parse(bytes, path);
  } catch (const UserError&) {
    throw UserError(where(path) + " is truncated or corrupted: no payload digest at its end");
  }
  if (undigested_ok) return bytes;
  throw UserError(where(path) + " was written before payload digests: re-save it (resave_mlp_policy in core/mlp.h)");
}

/// The bytes of the file at `path`; a file that cannot be read is a UserError.
std::string read_policy_file(const std::string& path) {
  try {
    return read_user_file(path, kMlpFile);
  } catch (const UserError& e) {
    bool missing = false;  // only a missing file gets the hint, not a FIFO or a link loop
    try {
      missing = path_kind(path, "") == PathKind::kMissing;
    } catch (const UserError&) {}
    if (!missing) throw;
    throw UserError(fmt::format("{} (train one with `tandem train --task locomotion`)", e.what()));
  }
}
}  // namespace

std::string MlpPolicy::inconsistency() const {
  if (weights.empty() || weights.size() != biases.size()) return "no layers, or a bias per layer missing";
  if (weights.front().cols() != obs_dim() || obs_denom.size() != obs_mean.size())
    return "the first layer does not match the normaliser";
  for (std::size_t k = 0; k < weights.size(); ++k) {
    if (biases[k].size() != weights[k].rows()) return fmt::format("layer {}'s bias does not match its weights", k);
    if (k > 0 && weights[k].cols() != weights[k - 1].rows()) return "layer sizes do not chain";
  }
  if (weights.back().rows() != action_dim() || action_high.size() != action_low.size())
    return "the last layer does not match the action range";
  if ((obs_denom.array() <= 0.0f).any()) return "non-positive normaliser std";
  return "";
}

void MlpPolicy::act(const float* obs, float* action) const {
  Eigen::VectorXf x = (Eigen::Map<const Eigen::VectorXf>(obs, obs_dim()) - obs_mean).cwiseQuotient(obs_denom);
  x = x.cwiseMax(-obs_clip).cwiseMin(obs_clip);
  for (std::size_t k = 0; k < weights.size(); ++k) {
    Eigen::VectorXf y = weights[k] * x + biases[k];
    if (k + 1 < weights.size()) {
      switch (activation) {
        case Activation::kElu: y = y.unaryExpr([](float v) { return v > 0.0f ? v : std::expm1(v); }); break;
        case Activation::kRelu: y = y.cwiseMax(0.0f); break;
        case Activation::kTanh: y = y.array().tanh(); break;
      }
    }
    x.swap(y);
  }
  for (int j = 0; j < action_dim(); ++j)
    action[j] = action_low[j] + 0.5f * (std::tanh(x[j]) + 1.0f) * (action_high[j] - action_low[j]);
}

void MlpPolicy::save(const std::string& path) const {
  const std::string bad = inconsistency();
  TANDEM_CHECK(bad.empty(), "MlpPolicy::save of an inconsistent policy: " + bad);
  std::ostringstream f(std::ios::out | std::ios::binary);
  f.write(kMagic, sizeof kMagic);
  write_i32(f, kVersion);
  write_i32(f, static_cast<std::int32_t>(layout_id.size()));
  f.write(layout_id.data(), static_cast<std::streamsize>(layout_id.size()));
  write_i32(f, static_cast<std::int32_t>(activation));
  auto vec = [&](const Eigen::VectorXf& v) {
    write_i32(f, static_cast<std::int32_t>(v.size()));
    write_floats(f, v.data(), v.size());
  };
  vec(obs_mean);
  vec(obs_denom);
  f.write(reinterpret_cast<const char*>(&obs_clip), sizeof obs_clip);
  vec(action_low);
  vec(action_high);
  write_i32(f, static_cast<std::int32_t>(weights.size()));
  for (std::size_t k = 0; k < weights.size(); ++k) {
    write_i32(f, static_cast<std::int32_t>(weights[k].rows()));
    write_i32(f, static_cast<std::int32_t>(weights[k].cols()));
    const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> w = weights[k];
    write_floats(f, w.data(), w.size());
    write_floats(f, biases[k].data(), biases[k].size());
  }
  write_file_atomic(path, with_digest_trailer(std::move(f).str()));
}

MlpPolicy MlpPolicy::load(const std::string& path) {
  const std::string bytes = read_policy_file(path);
  return parse(checked_payload(bytes, path, false), path);
}

void resave_mlp_policy(const std::string& in, const std::string& out) {
  const std::string bytes = read_policy_file(in);
  const std::string_view payload = checked_payload(bytes, in, true);
  parse(payload, in);
  write_file_atomic(out, with_digest_trailer(std::string(payload)));
}

}  // namespace tandem
