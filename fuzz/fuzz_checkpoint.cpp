// libFuzzer harness of the checkpoint reader (Ppo::load, resave_checkpoint; rl/checkpoint.h). Each input is read
// as the file itself (a libtorch archive without a digest is refused unless resaved: resave_checkpoint reads its
// header record), and as the archive of a file with a valid digest trailer appended, so that mutations reach the
// archive, the header record and the learner's state. The loading policies are tiny: a centralized one (3
// observations, 2 actions) and, for an archive that does not fit it, a decentralized one of two agents.
// TANDEM_FUZZ_WRITE_SEEDS=DIR writes the seed archives of fuzz/corpus/fuzz_checkpoint into DIR and exits.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "config/config.h"
#include "core/digest.h"
#include "fuzz_support.h"
#include "rl/checkpoint.h"
#include "rl/ppo.h"

namespace {

tandem::PpoConfig tiny_config() {
  tandem::PpoConfig c = tandem::load_config(std::string(TANDEM_SOURCE_DIR) + "/configs/paper.yaml").ppo;
  c.actor_hidden_dims = {8};
  c.critic_hidden_dims = {8};
  c.num_steps_per_env = 4;
  c.num_learning_epochs = 1;
  c.num_mini_batches = 1;
  c.num_threads = 1;
  return c;
}

tandem::PolicySpec centralized_spec() {
  tandem::PolicySpec s;
  s.obs_dim = 3;
  s.action_dim = 2;
  s.action_low.assign(2, -1.0f);
  s.action_high.assign(2, 1.0f);
  s.layout_id = "fuzz-v1";
  return s;
}

/// Two agents of a 7-entry observation, as tests/support/ppo_helpers.h's two_agent_spec.
tandem::PolicySpec agents_spec() {
  tandem::PolicySpec s;
  s.obs_dim = 7;
  s.action_dim = 4;
  s.action_low.assign(4, -1.0f);
  s.action_high.assign(4, 1.0f);
  s.layout_id = "fuzz-v1:agents";
  s.agents = {tandem::AgentSlice{{0, 1, 2, 3}, {0, 1}}, tandem::AgentSlice{{0, 1, 4, 5}, {3, 2}}};
  return s;
}

constexpr int kNumEnvs = 2;

/// One rollout and update on random observations, so that the optimizer has state to save.
void train_once(tandem::Ppo& ppo, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const int d = ppo.spec().obs_dim, a = ppo.spec().action_dim;
  std::vector<float> obs(kNumEnvs * d), actions(kNumEnvs * a), rewards(kNumEnvs);
  std::vector<std::uint8_t> dones(kNumEnvs, 0);
  for (int s = 0; s < ppo.config().num_steps_per_env; ++s) {
    for (float& x : obs) x = u(rng);
    ppo.act(obs.data(), actions.data());
    for (float& r : rewards) r = u(rng);
    ppo.process_env_step(rewards.data(), dones.data(), nullptr);
  }
  ppo.compute_returns(obs.data());
  ppo.update();
}

/// Saves a trained `ppo` as DIR/name.pt (digest trailer included) and DIR/name.archive (the archive alone).
void write_seed(tandem::Ppo& ppo, const std::string& dir, const std::string& name) {
  train_once(ppo, 7);
  const std::string file = dir + "/" + name + ".pt";
  ppo.save(file, 3);
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  tandem::fuzz::write_bytes(dir + "/" + name + ".archive", bytes.substr(0, bytes.size() - tandem::kDigestTrailerSize));
}

std::unique_ptr<tandem::Ppo> centralized, agents;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const tandem::PpoConfig cfg = tiny_config();
  if (const char* dir = std::getenv("TANDEM_FUZZ_WRITE_SEEDS")) {
    tandem::Ppo c(cfg, centralized_spec(), kNumEnvs, 1);
    write_seed(c, dir, "centralized");
    tandem::PpoConfig mappo = cfg;
    mappo.value_normalization = true;
    mappo.action_distribution = "squashed";
    tandem::Ppo a(mappo, agents_spec(), kNumEnvs, 2);
    write_seed(a, dir, "agents_value_norm");
    std::exit(0);
  }
  centralized = std::make_unique<tandem::Ppo>(cfg, centralized_spec(), kNumEnvs, 1);
  agents = std::make_unique<tandem::Ppo>(cfg, agents_spec(), kNumEnvs, 2);
  return 0;
}

namespace {

/// Ppo::load into the centralized policy, and into the decentralized one when the file does not fit the first.
void load_into_either(const std::string& path) {
  try {
    centralized->load(path);
    if (tandem::fuzz::verbose()) std::fprintf(stderr, "fuzz harness: read (centralized)\n");
  } catch (const tandem::UserError& e) {
    if (tandem::fuzz::verbose()) std::fprintf(stderr, "fuzz harness: UserError: %s\n", e.what());
    if (std::string(e.what()).find("does not fit this policy") == std::string::npos) return;
    tandem::fuzz::expect_user_error_or_success([&] { agents->load(path); });
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = tandem::fuzz::scratch_path("checkpoint.pt");
  static const std::string out = tandem::fuzz::scratch_path("resaved.pt");
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  tandem::fuzz::write_bytes(path, bytes);
  load_into_either(path);
  tandem::fuzz::expect_user_error_or_success([&] { tandem::resave_checkpoint(path, out); });
  tandem::fuzz::write_bytes(path, tandem::with_digest_trailer(std::string(bytes)));
  load_into_either(path);
  return 0;
}
