// libFuzzer harness of the frozen-policy reader (MlpPolicy::load, resave_mlp_policy; core/mlp.h). Each input is
// read twice: as the file itself (mostly stopped by the digest check), and as the payload of a file with a valid
// digest trailer appended, so that mutations reach the field parser. resave_mlp_policy reads the raw file too (it
// accepts an undigested payload).
// TANDEM_FUZZ_WRITE_SEEDS=DIR writes the seed payloads of fuzz/corpus/fuzz_mlp into DIR and exits.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "core/digest.h"
#include "core/mlp.h"
#include "fuzz_support.h"

namespace {

/// A small policy: `obs` inputs, the hidden layers `hidden`, `act` outputs, seeded random weights.
tandem::MlpPolicy small_policy(int obs, std::vector<int> hidden, int act, tandem::MlpPolicy::Activation a,
                               unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const auto fill = [&](auto& m) {
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = u(rng);
  };
  tandem::MlpPolicy p;
  p.activation = a;
  p.layout_id = "fuzz-v1:obs" + std::to_string(obs) + ":act" + std::to_string(act);
  hidden.push_back(act);
  int in = obs;
  for (int out : hidden) {
    p.weights.emplace_back(out, in);
    p.biases.emplace_back(out);
    fill(p.weights.back());
    fill(p.biases.back());
    in = out;
  }
  p.obs_mean.resize(obs);
  fill(p.obs_mean);
  p.obs_denom = Eigen::VectorXf::Constant(obs, 0.5f);
  p.action_low = -Eigen::VectorXf::Ones(act);
  p.action_high = Eigen::VectorXf::Ones(act);
  return p;
}

/// Saves `p` as DIR/name (the file, digest trailer included) and DIR/name minus the trailer (the payload).
void write_seed(const tandem::MlpPolicy& p, const std::string& dir, const std::string& name) {
  const std::string file = dir + "/" + name + ".mlp";
  p.save(file);
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  tandem::fuzz::write_bytes(dir + "/" + name + ".payload", bytes.substr(0, bytes.size() - tandem::kDigestTrailerSize));
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("TANDEM_FUZZ_WRITE_SEEDS")) {
    using A = tandem::MlpPolicy::Activation;
    write_seed(small_policy(6, {8}, 4, A::kElu, 1), dir, "elu_6_8_4");
    write_seed(small_policy(3, {4, 4}, 2, A::kTanh, 2), dir, "tanh_3_4_4_2");
    write_seed(small_policy(2, {}, 1, A::kRelu, 3), dir, "relu_2_1");
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = tandem::fuzz::scratch_path("policy.mlp");
  static const std::string out = tandem::fuzz::scratch_path("resaved.mlp");
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  tandem::fuzz::write_bytes(path, bytes);
  tandem::fuzz::expect_user_error_or_success([&] { tandem::MlpPolicy::load(path); });
  tandem::fuzz::expect_user_error_or_success([&] { tandem::resave_mlp_policy(path, out); });
  tandem::fuzz::write_bytes(path, tandem::with_digest_trailer(std::string(bytes)));
  tandem::fuzz::expect_user_error_or_success([&] { tandem::MlpPolicy::load(path); });
  return 0;
}
