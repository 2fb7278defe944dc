// libFuzzer harness of the checkpoint reader (Ppo::load, resave_checkpoint; rl/checkpoint.h), structure-aware.
// At start it trains and saves two tiny policies with the project's own code (Ppo::save): a centralized one (3
// observations, 2 actions) and a decentralized one of two agents, and keeps each archive's entries. An input is a
// recipe (FuzzedDataProvider): which template, then edits to its entries (remove a key; replace a value by an int,
// a double, a bool, a string or a tensor of any dtype and shape, as parameter or buffer; poke a NaN, an infinity or
// a huge value into a tensor; reshape it; change its dtype; make it non-contiguous; swap the optimizer state for
// one of another size or none), then the archive is written by libtorch, with a valid digest trailer (Ppo::load
// into the policy of the template) or without one (resave_checkpoint, which reads the header record). Byte-level
// mutation of the archive mostly fuzzes libtorch's own zip, pickle and TorchScript readers, which crash on hostile
// archives (fuzz/known/README.md): checkpoints are trusted input there, and this harness fuzzes what tandem reads.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <torch/torch.h>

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

/// One entry of an archive: a value (a tensor is written as a parameter or a buffer), or the optimizer's state.
struct Entry {
  std::string key;
  c10::IValue value;
  bool buffer = false;
  bool optimizer = false;
};

/// A saved checkpoint's entries, the loading policy and Adam optimizers over its parameters' shapes.
struct Template {
  std::unique_ptr<tandem::Ppo> ppo;
  std::vector<Entry> entries;
  std::vector<torch::Tensor> params;            ///< shaped as the policy's, for the optimizers below
  std::unique_ptr<torch::optim::Adam> stepped;  ///< with state, as after training
  std::unique_ptr<torch::optim::Adam> fresh;    ///< without state
  std::unique_ptr<torch::optim::Adam> other;    ///< over one parameter more
};

Template make_template(const tandem::PpoConfig& cfg, const tandem::PolicySpec& spec, std::uint64_t seed) {
  Template t;
  t.ppo = std::make_unique<tandem::Ppo>(cfg, spec, kNumEnvs, seed);
  train_once(*t.ppo, static_cast<unsigned>(seed));
  const std::string path = tandem::fuzz::scratch_path("template.pt");
  t.ppo->save(path, 3);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::remove(path.c_str());
  torch::serialize::InputArchive ar;
  ar.load_from(bytes.data(), bytes.size() - tandem::kDigestTrailerSize);
  for (const std::string& key : ar.keys()) {
    if (key == "optimizer") {
      t.entries.push_back({key, c10::IValue(), false, true});
      continue;
    }
    torch::Tensor tensor;
    if (ar.try_read(key, tensor)) {
      t.entries.push_back({key, c10::IValue(tensor), false, false});
      if (key.rfind("actor.", 0) == 0 || key.rfind("critic.", 0) == 0 || key == "log_std")
        t.params.push_back(torch::zeros_like(tensor).requires_grad_(true));
    } else if (ar.try_read(key, tensor, /*is_buffer=*/true)) {
      t.entries.push_back({key, c10::IValue(tensor), true, false});
    } else {
      c10::IValue v;
      ar.read(key, v);
      t.entries.push_back({key, v, false, false});
    }
  }
  const auto adam = [](const std::vector<torch::Tensor>& params, bool step) {
    auto a = std::make_unique<torch::optim::Adam>(params, torch::optim::AdamOptions(1e-3));
    if (step) {
      for (const auto& p : params) p.mutable_grad() = torch::ones_like(p);
      a->step();
    }
    return a;
  };
  t.stepped = adam(t.params, true);
  t.fresh = adam(t.params, false);
  std::vector<torch::Tensor> more = t.params;
  more.push_back(torch::zeros({1}).requires_grad_(true));
  t.other = adam(more, true);
  return t;
}

std::vector<Template> templates;

double special_double(FuzzedDataProvider& in) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double specials[] = {std::nan(""), kInf, -kInf, 0.0, -0.0, 1.0, -1.0, 0.5, 1e308, -1e308, 5e-324, 1e9};
  return in.ConsumeBool() ? in.PickValueInArray(specials) : in.ConsumeFloatingPoint<double>();
}

torch::Dtype some_dtype(FuzzedDataProvider& in) {
  const torch::Dtype dtypes[] = {torch::kFloat, torch::kDouble, torch::kLong, torch::kInt,  torch::kBool,
                                 torch::kUInt8, torch::kInt8,   torch::kHalf, torch::kShort};
  return in.PickValueInArray(dtypes);
}

/// A tensor of any (small) shape and dtype, its values from the input.
torch::Tensor some_tensor(FuzzedDataProvider& in) {
  std::vector<int64_t> sizes(in.ConsumeIntegralInRange<int>(0, 3));
  int64_t n = 1;
  for (auto& s : sizes) n *= (s = in.ConsumeIntegralInRange<int64_t>(0, 9));
  std::vector<double> values(static_cast<std::size_t>(n));
  for (double& v : values) v = special_double(in);
  return torch::tensor(values, torch::kDouble).reshape(sizes).to(some_dtype(in));
}

/// `t` with one of the edits a corrupt file could hold.
torch::Tensor edit_tensor(torch::Tensor t, FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 4)) {
    case 0: {  // one entry NaN, infinite or huge
      t = t.contiguous();
      if (t.numel() == 0) return t;
      const int64_t i = in.ConsumeIntegralInRange<int64_t>(0, t.numel() - 1);
      if (t.scalar_type() == torch::kDouble) t.data_ptr<double>()[i] = special_double(in);
      if (t.scalar_type() == torch::kFloat) {
        constexpr float kMax = std::numeric_limits<float>::max();
        const float specials[] = {std::nanf(""), std::numeric_limits<float>::infinity(), kMax, -kMax, 1e-45f, -0.0f};
        t.data_ptr<float>()[i] = in.PickValueInArray(specials);
      }
      return t;
    }
    case 1:  // the same values in another shape, or fewer of them
      return in.ConsumeBool() ? t.reshape(-1)
                              : t.reshape(-1).narrow(0, 0, in.ConsumeIntegralInRange<int64_t>(0, t.numel()));
    case 2: return t.to(some_dtype(in));
    case 3:  // non-contiguous
      return t.dim() >= 2 ? t.transpose(0, 1) : torch::stack({t, t}, -1).select(-1, 0);
    default: return t.unsqueeze(0);
  }
}

/// The archive of template `t` with the edits `in` asks for, serialized by libtorch.
std::string edited_archive(const Template& t, FuzzedDataProvider& in) {
  std::vector<Entry> entries = t.entries;
  torch::optim::Adam* optimizer = t.stepped.get();
  for (int e = in.ConsumeIntegralInRange<int>(0, 6); e > 0 && !entries.empty(); --e) {
    const std::size_t k = in.ConsumeIntegralInRange<std::size_t>(0, entries.size() - 1);
    Entry& entry = entries[k];
    if (entry.optimizer) {
      torch::optim::Adam* choices[] = {t.fresh.get(), t.other.get(), nullptr};
      optimizer = in.PickValueInArray(choices);
      continue;
    }
    switch (in.ConsumeIntegralInRange<int>(0, 7)) {
      case 0: entries.erase(entries.begin() + static_cast<std::ptrdiff_t>(k)); break;
      case 1: entry.value = c10::IValue(in.ConsumeIntegral<int64_t>()); break;
      case 2: entry.value = c10::IValue(special_double(in)); break;
      case 3: entry.value = c10::IValue(in.ConsumeBool()); break;
      case 4: entry.value = c10::IValue(in.ConsumeRandomLengthString(40)); break;
      case 5:
        entry.value = c10::IValue(some_tensor(in));
        entry.buffer = in.ConsumeBool();
        break;
      default:
        if (entry.value.isTensor()) entry.value = c10::IValue(edit_tensor(entry.value.toTensor().clone(), in));
        break;
    }
  }
  torch::serialize::OutputArchive ar;
  for (const Entry& entry : entries) {
    if (entry.optimizer) {
      if (!optimizer) continue;
      torch::serialize::OutputArchive sub;
      optimizer->save(sub);
      ar.write(entry.key, sub);
    } else if (entry.value.isTensor()) {
      ar.write(entry.key, entry.value.toTensor(), entry.buffer);
    } else {
      ar.write(entry.key, entry.value);
    }
  }
  std::ostringstream out(std::ios::out | std::ios::binary);
  ar.save_to(out);
  return std::move(out).str();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const tandem::PpoConfig cfg = tiny_config();
  templates.push_back(make_template(cfg, centralized_spec(), 1));
  tandem::PpoConfig mappo = cfg;
  mappo.value_normalization = true;
  mappo.action_distribution = tandem::ActionDistribution::kSquashed;
  templates.push_back(make_template(mappo, agents_spec(), 2));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = tandem::fuzz::scratch_path("checkpoint.pt");
  static const std::string out = tandem::fuzz::scratch_path("resaved.pt");
  FuzzedDataProvider in(data, size);
  const Template& t = templates[in.ConsumeBool() ? 1 : 0];
  const bool digested = !in.ConsumeBool();  // an empty input: the centralized template as saved, digested
  std::string archive;
  try {
    archive = edited_archive(t, in);
  } catch (const c10::Error&) {
    return -1;  // an edit libtorch does not write (e.g. a tensor it cannot serialize): no input for the reader
  }
  tandem::fuzz::write_bytes(path, digested ? tandem::with_digest_trailer(archive) : archive);
  tandem::fuzz::expect_user_error_or_success([&] { t.ppo->load(path); });
  if (!digested) tandem::fuzz::expect_user_error_or_success([&] { tandem::resave_checkpoint(path, out); });
  return 0;
}
