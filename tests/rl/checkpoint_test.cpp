// Ppo::save and Ppo::load, i.e. rl/checkpoint.cpp: round trips, refusals, and the shipped models.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <string_view>

#include <torch/torch.h>

#include "core/digest.h"
#include "core/error.h"
#include "core/io.h"
#include "rl/checkpoint.h"
#include "rl/ppo.h"
#include "support/ppo_helpers.h"

namespace tandem {
namespace {

using namespace tandem::testing;

TEST(Ppo, CheckpointRoundTripRestoresPolicyAndTraining) {
  const PpoConfig c = small_config();
  const PolicySpec s = make_spec(5, 2);
  const int envs = 4;
  Ppo a(c, s, envs, 1);
  std::mt19937 rng(9);
  run_iteration(a, rng, zero_reward);
  run_iteration(a, rng, [](const float* x) { return x[0]; });
  const std::string path = temp_file("roundtrip.pt");
  a.save(path, 7);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

  Ppo b(c, s, envs, 12345);
  EXPECT_EQ(b.load(path), 7);
  EXPECT_EQ(b.learning_rate(), a.learning_rate());
  const std::vector<float> obs = random_vector(envs * 5, rng, 3.0f);
  expect_same_policy(a, b, obs, envs);

  // Adam state, normaliser and sampler state came along: training goes on identically.
  std::mt19937 rng_a(5), rng_b(5);
  const auto reward = [](const float* x) { return -x[1]; };
  const PpoUpdateStats sa = run_iteration(a, rng_a, reward), sb = run_iteration(b, rng_b, reward);
  EXPECT_EQ(sa.value_loss, sb.value_loss);
  expect_same_policy(a, b, obs, envs);
  std::filesystem::remove(path);
}

TEST(Ppo, LoadRefusesMissingCorruptAndIncompatibleCheckpoints) {
  const PpoConfig c = small_config();
  const PolicySpec s = make_spec(5, 2);
  Ppo a(c, s, 2, 1);
  const std::string path = temp_file("compat.pt");
  a.save(path, 3);

  Ppo b(c, s, 2, 2);
  std::vector<float> before(4), after(4);
  const std::vector<float> obs(10, 0.5f);
  b.act_deterministic(obs.data(), before.data(), 2);

  expect_user_error([&] { b.load(temp_file("does_not_exist.pt")); }, "does_not_exist.pt");

  const std::string junk = temp_file("junk.pt");
  {
    std::ofstream out(junk, std::ios::binary);
    std::mt19937 rng(1);
    for (int i = 0; i < 4096; ++i) out.put(static_cast<char>(rng() & 0xff));
  }
  expect_user_error([&] { b.load(junk); }, "junk.pt");

  const std::string truncated = temp_file("truncated.pt");
  {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  expect_user_error([&] { b.load(truncated); }, "truncated.pt");

  Ppo other_layout(c, make_spec(5, 2, "other-v2"), 2, 1);
  expect_user_error([&] { other_layout.load(path); }, "layout_id");
  Ppo other_obs(c, make_spec(6, 2), 2, 1);
  expect_user_error([&] { other_obs.load(path); }, "obs_dim");
  PpoConfig wider = c;
  wider.actor_hidden_dims = {64, 32};
  Ppo other_net(wider, s, 2, 1);
  expect_user_error([&] { other_net.load(path); }, "actor_hidden_dims");

  b.act_deterministic(obs.data(), after.data(), 2);
  EXPECT_EQ(before, after) << "a failed load must leave the policy as it was";
  EXPECT_EQ(b.load(path), 3);
  for (const auto& f : {path, junk, truncated}) std::filesystem::remove(f);
}

TEST(PpoAgents, CheckpointRoundTripAndStructureChecks) {
  PpoConfig c = small_config();
  c.value_normalization = true;
  const PolicySpec s = two_agent_spec();
  const int envs = 4;
  Ppo a(c, s, envs, 1);
  std::mt19937 rng(9);
  const auto reward = [](const float* x) { return 50.0f + x[0] - x[2]; };
  run_iteration(a, rng, reward);
  run_iteration(a, rng, reward);
  const std::string path = temp_file("agents_roundtrip.pt");
  a.save(path, 2);

  PpoConfig off = c;
  off.value_normalization = false;  // adopted from the checkpoint, with its statistics
  Ppo b(off, s, envs, 99);
  EXPECT_EQ(b.load(path), 2);
  EXPECT_TRUE(b.config().value_normalization);
  const std::vector<float> obs = random_vector(envs * 7, rng, 2.0f);
  expect_same_policy(a, b, obs, envs);
  std::mt19937 rng_a(5), rng_b(5);
  EXPECT_EQ(run_iteration(a, rng_a, reward).surrogate_loss, run_iteration(b, rng_b, reward).surrogate_loss);

  // A centralized policy refuses the decentralized checkpoint, and the other way round, naming the actor.
  Ppo centralized(c, make_spec(7, 4, "test-v1:agents"), envs, 1);
  expect_user_error([&] { centralized.load(path); }, "actor decentralized: 2 agents of 4 observations and 2 actions");
  const std::string central_path = temp_file("agents_central.pt");
  centralized.save(central_path, 1);
  Ppo d(c, s, envs, 3);
  std::vector<float> before(envs * 4), after(envs * 4);
  d.act_deterministic(obs.data(), before.data(), envs);
  expect_user_error([&] { d.load(central_path); }, "actor centralized (this policy: decentralized");
  // Same sizes, other entries: named per agent.
  PolicySpec moved = s;
  moved.agents[1].obs_indices = {0, 1, 4, 6};
  Ppo e(c, moved, envs, 1);
  expect_user_error([&] { e.load(path); }, "agent 2 obs_indices");
  PolicySpec swapped = s;
  swapped.agents[1].action_indices = {2, 3};
  Ppo f(c, swapped, envs, 1);
  expect_user_error([&] { f.load(path); }, "agent 2 action_indices");
  d.act_deterministic(obs.data(), after.data(), envs);
  EXPECT_EQ(before, after) << "a failed load must leave the policy as it was";
  for (const auto& p : {path, central_path}) std::filesystem::remove(p);
}

/// A small saved policy and its file's bytes.
struct Saved {
  std::string path, bytes;
};
Saved save_small(const std::string& name) {
  Ppo a(small_config(), make_spec(5, 2), 2, 1);
  std::mt19937 rng(4);
  run_iteration(a, rng, zero_reward);
  Saved s{temp_file(name), ""};
  a.save(s.path, 4);
  s.bytes = read_file(s.path);
  return s;
}

/// Writes `bytes` to the temp file `name` and returns its path.
std::string write_temp(const std::string& name, const std::string& bytes) {
  const std::string path = temp_file(name);
  write_file_atomic(path, bytes);
  return path;
}

TEST(Checkpoint, TheFileIsTheArchiveAndItsDigest) {
  const Saved s = save_small("digest.pt");
  ASSERT_GT(s.bytes.size(), 4000u + kDigestTrailerSize);
  const std::string archive = s.bytes.substr(0, s.bytes.size() - kDigestTrailerSize);
  EXPECT_EQ(s.bytes, with_digest_trailer(archive));
  EXPECT_EQ(archive.substr(0, 4), std::string("PK\x03\x04", 4)) << "a libtorch (zip) archive";
  Ppo b(small_config(), make_spec(5, 2), 2, 2);
  EXPECT_EQ(b.load(s.path), 4);
  std::filesystem::remove(s.path);
}

TEST(Checkpoint, OverwrittenTruncatedOrForeignBytesAreUserErrors) {
  const Saved s = save_small("corrupt_src.pt");
  const std::size_t archive_size = s.bytes.size() - kDigestTrailerSize;
  Ppo b(small_config(), make_spec(5, 2), 2, 2);
  std::vector<float> before(4), after(4);
  const std::vector<float> obs(10, 0.5f);
  b.act_deterministic(obs.data(), before.data(), 2);

  std::string overwritten = s.bytes;
  std::mt19937 rng(2);
  for (std::size_t i = 0; i < 4000; ++i) overwritten[archive_size / 2 - 2000 + i] = static_cast<char>(rng() & 0xff);
  const std::string corrupted = write_temp("overwritten.pt", overwritten);
  expect_user_error([&] { b.load(corrupted); }, "checkpoint '" + corrupted + "' is corrupted: payload digest ");
  const std::string recorded = to_hex(sha256(s.bytes.substr(0, archive_size)));
  expect_user_error([&] { b.load(corrupted); }, " does not match the recorded " + recorded);

  std::string one_bit = s.bytes;
  one_bit[archive_size - 30] ^= 0x01;  // one bit near the archive's end
  const std::string flipped = write_temp("one_bit.pt", one_bit);
  expect_user_error([&] { b.load(flipped); }, "is corrupted");

  for (const std::size_t cut : {std::size_t{1}, kDigestTrailerSize + 1, s.bytes.size() / 2, s.bytes.size() - 8}) {
    const std::string truncated = write_temp("truncated.pt", s.bytes.substr(0, s.bytes.size() - cut));
    expect_user_error([&] { b.load(truncated); },
                      "checkpoint '" + truncated + "' is truncated or not a tandem checkpoint");
  }
  std::string zip_magic = s.bytes;
  zip_magic.replace(0, 2, "XX");
  const std::string foreign = write_temp("magic.pt", zip_magic);
  expect_user_error([&] { b.load(foreign); }, "is corrupted");
  std::string trailer_tag = s.bytes;
  trailer_tag[archive_size] = 'T';
  const std::string no_tag = write_temp("trailer_tag.pt", trailer_tag);
  expect_user_error([&] { b.load(no_tag); }, "is truncated or not a tandem checkpoint");

  b.act_deterministic(obs.data(), after.data(), 2);
  EXPECT_EQ(before, after) << "a failed load must leave the policy as it was";
  for (const auto& f : {s.path, corrupted, flipped, temp_file("truncated.pt"), foreign, no_tag})
    std::filesystem::remove(f);
}

TEST(Checkpoint, AnUndigestedCheckpointIsRefusedUntilReSaved) {
  const Saved s = save_small("resave_src.pt");
  const std::string old = write_temp("undigested.pt", s.bytes.substr(0, s.bytes.size() - kDigestTrailerSize));
  Ppo b(small_config(), make_spec(5, 2), 2, 2);
  expect_user_error([&] { b.load(old); }, "checkpoint '" + old + "' was written before payload digests: re-save it");
  const std::string upgraded = temp_file("resaved.pt");
  resave_checkpoint(old, upgraded);
  EXPECT_EQ(read_file(upgraded), s.bytes) << "the archive byte for byte, and its digest";
  EXPECT_EQ(b.load(upgraded), 4);
  resave_checkpoint(upgraded, upgraded);
  EXPECT_EQ(read_file(upgraded), s.bytes) << "a digested checkpoint re-saves as itself";
  EXPECT_FALSE(std::filesystem::exists(upgraded + ".tmp"));

  std::string corrupted = s.bytes;
  corrupted[100] ^= 0x10;
  const std::string bad = write_temp("resave_bad.pt", corrupted);
  expect_user_error([&] { resave_checkpoint(bad, temp_file("resave_out.pt")); }, "is corrupted");
  EXPECT_FALSE(std::filesystem::exists(temp_file("resave_out.pt")));
  const std::string junk = write_temp("resave_junk.pt", std::string(5000, 'j'));
  expect_user_error([&] { resave_checkpoint(junk, temp_file("resave_out.pt")); }, "resave_junk.pt");
  for (const auto& f : {s.path, old, upgraded, bad, junk}) std::filesystem::remove(f);
}

TEST(Checkpoint, AFailedSaveIsAUserErrorNamingThePathAndLeavesNoTemporary) {
  Ppo a(small_config(), make_spec(5, 2), 2, 1);
  const std::string missing = temp_file("no_such_dir/x.pt");
  expect_user_error([&] { a.save(missing, 1); }, "cannot write '" + missing + "': No such file or directory");
  EXPECT_FALSE(std::filesystem::exists(missing + ".tmp"));
  expect_user_error([&] { a.save("/dev/full", 1); }, "cannot write '/dev/full': No space left on device");
  // An existing checkpoint survives a failed overwrite: a read-only directory refuses the temporary file.
  const std::string dir = temp_file("read_only_dir");
  std::filesystem::create_directories(dir);
  const std::string kept = dir + "/kept.pt";
  a.save(kept, 2);
  const std::string before = read_file(kept);
  std::filesystem::permissions(dir, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  if (::access(dir.c_str(), W_OK) != 0) {  // root writes anyway
    expect_user_error([&] { a.save(kept, 3); }, "cannot write '" + kept + "': Permission denied");
    EXPECT_EQ(read_file(kept), before);
    EXPECT_FALSE(std::filesystem::exists(kept + ".tmp"));
  }
  std::filesystem::permissions(dir, std::filesystem::perms::owner_all);
  std::filesystem::remove_all(dir);
}

/// The policy a checkpoint was written for, read from its own header record with torch.
struct StoredPolicy {
  PpoConfig cfg;
  PolicySpec spec;
  bool has_num_agents = false, has_value_normalization = false;
};

StoredPolicy stored_policy(const std::string& path) {
  const std::string bytes = read_file(path);
  const std::optional<std::string_view> archive = verified_payload(bytes, path);
  EXPECT_TRUE(archive.has_value()) << path << " has no payload digest";
  torch::serialize::InputArchive ar;
  ar.load_from(archive ? archive->data() : bytes.data(), archive ? archive->size() : bytes.size());
  const auto value = [&](const std::string& key) {
    c10::IValue v;
    ar.read(key, v);
    return v;
  };
  const auto ints = [&](const std::string& key) {
    torch::Tensor t;
    ar.read(key, t);
    t = t.to(torch::kLong).contiguous();
    return std::vector<int64_t>(t.data_ptr<int64_t>(), t.data_ptr<int64_t>() + t.numel());
  };
  const auto floats = [&](const std::string& key) {
    torch::Tensor t;
    ar.read(key, t);
    t = t.to(torch::kFloat).contiguous();
    return std::vector<float>(t.data_ptr<float>(), t.data_ptr<float>() + t.numel());
  };
  StoredPolicy p;
  p.spec.obs_dim = static_cast<int>(value("spec.obs_dim").toInt());
  p.spec.action_dim = static_cast<int>(value("spec.action_dim").toInt());
  p.spec.layout_id = value("spec.layout_id").toStringRef();
  p.spec.action_low = floats("spec.action_low");
  p.spec.action_high = floats("spec.action_high");
  c10::IValue v;
  p.has_num_agents = ar.try_read("spec.num_agents", v);
  if (p.has_num_agents && v.toInt() > 0) {
    const std::vector<int64_t> obs = ints("spec.agents.obs_indices"), act = ints("spec.agents.action_indices");
    const auto k = static_cast<std::size_t>(v.toInt());
    for (std::size_t i = 0; i < k; ++i) {
      AgentSlice s;
      for (std::size_t j = 0; j < obs.size() / k; ++j)
        s.obs_indices.push_back(static_cast<int>(obs[i * obs.size() / k + j]));
      for (std::size_t j = 0; j < act.size() / k; ++j)
        s.action_indices.push_back(static_cast<int>(act[i * act.size() / k + j]));
      p.spec.agents.push_back(s);
    }
  }
  p.has_value_normalization = ar.try_read("config.value_normalization", v);
  p.cfg = small_config();
  p.cfg.actor_hidden_dims.clear();
  p.cfg.critic_hidden_dims.clear();
  for (int64_t w : ints("config.actor_hidden_dims")) p.cfg.actor_hidden_dims.push_back(static_cast<int>(w));
  for (int64_t w : ints("config.critic_hidden_dims")) p.cfg.critic_hidden_dims.push_back(static_cast<int>(w));
  p.cfg.activation = parse_activation(value("config.activation").toStringRef()).value();
  p.cfg.normalize_observations = value("config.normalize_observations").toBool();
  return p;
}

TEST(Checkpoint, TheShippedModelsCarryDigestsAndTheOneHeaderLayout) {
  // The mappo files hold a decentralized actor with value normalization, the others a centralized one without.
  struct Shipped {
    const char* name;
    std::size_t agents;
    bool value_normalization;
  };
  for (const Shipped& m :
       {Shipped{"ppo_paper_recipe", 0, false}, Shipped{"ppo_centralized", 0, false}, Shipped{"mappo", 2, true},
        Shipped{"mappo_paper_recipe", 2, true}, Shipped{"locomotion", 0, false}, Shipped{"seeds/ppo_ours_s2", 0, false},
        Shipped{"seeds/ppo_ours_s3", 0, false}}) {
    const std::string path = std::string(TANDEM_SOURCE_DIR) + "/models/" + m.name + ".pt";
    const StoredPolicy stored = stored_policy(path);
    EXPECT_TRUE(stored.has_num_agents && stored.has_value_normalization) << m.name;
    EXPECT_EQ(stored.spec.agents.size(), m.agents) << m.name;
    PpoConfig cfg = stored.cfg;
    cfg.value_normalization = !m.value_normalization;  // adopted from the checkpoint
    Ppo ppo(cfg, stored.spec, 2, 1);
    EXPECT_GT(ppo.load(path), 0) << m.name;
    EXPECT_EQ(ppo.config().value_normalization, m.value_normalization) << m.name;
    EXPECT_EQ(ppo.config().action_distribution, ActionDistribution::kClipped) << m.name;

    // What it writes reads back as the same policy.
    const std::string copy = temp_file("shipped_" + std::filesystem::path(m.name).filename().string() + ".pt");
    ppo.save(copy, 5);
    Ppo again(cfg, stored.spec, 2, 2);
    EXPECT_EQ(again.load(copy), 5) << m.name;
    std::mt19937 rng(3);
    expect_same_policy(ppo, again, random_vector(2 * stored.spec.obs_dim, rng, 2.0f), 2);
    std::filesystem::remove(copy);
  }
}

}  // namespace
}  // namespace tandem
