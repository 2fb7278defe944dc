#include "core/mlp.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <fstream>

#include "core/error.h"

namespace tandem {

namespace {
constexpr char kMagic[8] = {'T', 'A', 'N', 'D', 'E', 'M', 'L', 'P'};
constexpr std::int32_t kVersion = 1;

void write_i32(std::ofstream& f, std::int32_t v) { f.write(reinterpret_cast<const char*>(&v), sizeof v); }
void write_floats(std::ofstream& f, const float* p, Eigen::Index n) {
  f.write(reinterpret_cast<const char*>(p), static_cast<std::streamsize>(sizeof(float) * n));
}

struct Reader {
  std::ifstream f;
  std::string path;
  std::int32_t i32(const char* what) {
    std::int32_t v = 0;
    if (!f.read(reinterpret_cast<char*>(&v), sizeof v)) throw UserError(fmt::format("{}: truncated at {}", path, what));
    return v;
  }
  void floats(float* p, Eigen::Index n, const char* what) {
    if (!f.read(reinterpret_cast<char*>(p), static_cast<std::streamsize>(sizeof(float) * n)))
      throw UserError(fmt::format("{}: truncated at {}", path, what));
  }
  int size(const char* what, int max) {
    const std::int32_t v = i32(what);
    if (v < 0 || v > max) throw UserError(fmt::format("{}: {} = {} is out of range [0, {}]", path, what, v, max));
    return v;
  }
  Eigen::VectorXf vector(const char* what) {
    Eigen::VectorXf v(size(what, 1 << 16));
    floats(v.data(), v.size(), what);
    return v;
  }
};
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
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw UserError("cannot write " + path);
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
  if (!f) throw UserError("failed writing " + path);
}

MlpPolicy MlpPolicy::load(const std::string& path) {
  Reader r{std::ifstream(path, std::ios::binary), path};
  if (!r.f) throw UserError(fmt::format("cannot read frozen policy {} (train one with `tandem train --task locomotion`)", path));
  char magic[8] = {};
  if (!r.f.read(magic, sizeof magic) || std::string(magic, 8) != std::string(kMagic, 8))
    throw UserError(path + ": not a frozen tandem policy (bad magic)");
  const std::int32_t version = r.i32("version");
  if (version != kVersion) throw UserError(fmt::format("{}: version {} is not {}", path, version, kVersion));
  MlpPolicy p;
  p.layout_id.resize(r.size("layout_id length", 1024));
  if (!r.f.read(p.layout_id.data(), static_cast<std::streamsize>(p.layout_id.size())))
    throw UserError(path + ": truncated at layout_id");
  const int act = r.size("activation", 2);
  p.activation = static_cast<Activation>(act);
  p.obs_mean = r.vector("obs_mean");
  p.obs_denom = r.vector("obs_denom");
  r.floats(&p.obs_clip, 1, "obs_clip");
  p.action_low = r.vector("action_low");
  p.action_high = r.vector("action_high");
  const int layers = r.size("layers", 64);
  for (int k = 0; k < layers; ++k) {
    const int rows = r.size("rows", 1 << 16), cols = r.size("cols", 1 << 16);
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> w(rows, cols);
    r.floats(w.data(), w.size(), "weights");
    p.weights.emplace_back(w);
    Eigen::VectorXf b(rows);
    r.floats(b.data(), b.size(), "biases");
    p.biases.push_back(b);
  }
  const std::string bad = p.inconsistency();
  if (!bad.empty()) throw UserError(path + ": " + bad);
  return p;
}

}  // namespace tandem
