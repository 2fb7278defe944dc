#include "core/mlp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <utility>

#include "core/digest.h"
#include "support/files.h"

namespace tandem {
namespace {

/// 2 -> 2 (ELU) -> 1, normaliser mean 1, denom 2, action range [-2, 4].
MlpPolicy tiny() {
  MlpPolicy p;
  Eigen::MatrixXf w0(2, 2), w1(1, 2);
  w0 << 1.0f, 0.0f, 0.0f, -1.0f;
  w1 << 1.0f, 1.0f;
  p.weights = {w0, w1};
  p.biases = {Eigen::Vector2f(0.0f, 0.0f), Eigen::VectorXf::Constant(1, 0.5f)};
  p.obs_mean = Eigen::Vector2f(1.0f, 1.0f);
  p.obs_denom = Eigen::Vector2f(2.0f, 2.0f);
  p.action_low = Eigen::VectorXf::Constant(1, -2.0f);
  p.action_high = Eigen::VectorXf::Constant(1, 4.0f);
  p.layout_id = "tiny";
  return p;
}

TEST(MlpPolicy, ActAgainstHandValues) {
  const MlpPolicy p = tiny();
  // obs (3, 3): normalised (1, 1); hidden (1, -1) -> ELU (1, e^-1 - 1); out 1 + e^-1 - 1 + 0.5 = e^-1 + 0.5.
  const float obs[2] = {3.0f, 3.0f};
  float a = 0.0f;
  p.act(obs, &a);
  const double y = std::exp(-1.0) + 0.5;
  EXPECT_NEAR(a, -2.0 + 0.5 * (std::tanh(y) + 1.0) * 6.0, 1e-5);
  // The normaliser clips at 5: obs 101 reads as 5, not 50.
  const float far[2] = {101.0f, 1.0f};
  p.act(far, &a);
  EXPECT_NEAR(a, -2.0 + 0.5 * (std::tanh(5.0 + 0.5) + 1.0) * 6.0, 1e-5);
}

class MlpFileTest : public testing::TempDirTest {
 protected:
  MlpFileTest() : TempDirTest("tandem_mlp") {}
};

TEST_F(MlpFileTest, SaveLoadRoundTripsAndBadFilesAreUserErrors) {
  const MlpPolicy p = tiny();
  p.save(file("p.mlp"));
  const MlpPolicy q = MlpPolicy::load(file("p.mlp"));
  EXPECT_EQ(q.layout_id, "tiny");
  const float obs[2] = {0.3f, -2.0f};
  float a = 0.0f, b = 0.0f;
  p.act(obs, &a);
  q.act(obs, &b);
  EXPECT_EQ(a, b);
  EXPECT_THROW(MlpPolicy::load(file("missing.mlp")), UserError);
  EXPECT_THROW(MlpPolicy::load(write("text.mlp", "not a policy")), UserError);
  std::ifstream in(file("p.mlp"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THROW(MlpPolicy::load(write("cut.mlp", bytes.substr(0, bytes.size() - 3))), UserError);
}

TEST_F(MlpFileTest, TheDigestCatchesOverwrittenTruncatedAndForeignBytes) {
  const std::string path = file("p.mlp");
  tiny().save(path);
  const std::string bytes = testing::read_all(path);
  ASSERT_GT(bytes.size(), kDigestTrailerSize);
  const std::string payload = bytes.substr(0, bytes.size() - kDigestTrailerSize);
  EXPECT_EQ(bytes, with_digest_trailer(payload)) << "the file is its payload and the payload's digest";

  std::string flipped = bytes;
  flipped[payload.size() / 2] ^= 0x40;  // inside a weight: still a well-formed policy, only the digest can tell
  const std::string corrupted = write("flipped.mlp", flipped);
  const std::string msg = testing::user_error([&] { MlpPolicy::load(corrupted); });
  EXPECT_NE(msg.find("frozen policy '" + corrupted + "' is corrupted: payload digest " +
                     to_hex(sha256(flipped.substr(0, payload.size()))) + " does not match the recorded " +
                     to_hex(sha256(payload))),
            std::string::npos)
      << msg;
  for (std::size_t cut : {std::size_t{1}, kDigestTrailerSize, bytes.size() / 2}) {
    const std::string cut_path = write("cut.mlp", bytes.substr(0, bytes.size() - cut));
    EXPECT_NE(testing::user_error([&] { MlpPolicy::load(cut_path); }).find("cut.mlp"), std::string::npos) << cut;
  }
  std::string foreign = bytes;
  foreign[0] = 'X';
  const std::string bad_magic = write("magic.mlp", foreign);
  EXPECT_NE(testing::user_error([&] { MlpPolicy::load(bad_magic); }).find("bad magic"), std::string::npos);
}

TEST_F(MlpFileTest, AnUndigestedFileIsRefusedUntilReSaved) {
  const std::string path = file("p.mlp");
  tiny().save(path);
  const std::string bytes = testing::read_all(path);
  const std::string old = write("old.mlp", bytes.substr(0, bytes.size() - kDigestTrailerSize));
  const std::string msg = testing::user_error([&] { MlpPolicy::load(old); });
  EXPECT_NE(msg.find("'" + old + "' was written before payload digests: re-save it"), std::string::npos) << msg;
  resave_mlp_policy(old, file("new.mlp"));
  EXPECT_EQ(testing::read_all(file("new.mlp")), bytes) << "the payload byte for byte, and its digest";
  EXPECT_EQ(MlpPolicy::load(file("new.mlp")).layout_id, "tiny");
  resave_mlp_policy(file("new.mlp"), file("again.mlp"));
  EXPECT_EQ(testing::read_all(file("again.mlp")), bytes) << "a digested file re-saves as itself";
}

TEST_F(MlpFileTest, AFailedSaveIsAUserErrorAndLeavesNoTemporary) {
  const std::string missing = file("no_such_dir/p.mlp");
  const std::string msg = testing::user_error([&] { tiny().save(missing); });
  EXPECT_NE(msg.find("cannot write '" + missing + "': No such file or directory"), std::string::npos) << msg;
  EXPECT_FALSE(std::filesystem::exists(missing + ".tmp"));
  EXPECT_NE(testing::user_error([&] { tiny().save("/dev/full"); }).find("cannot write '/dev/full': No space left"),
            std::string::npos);
}

TEST(MlpPolicy, TheShippedLocomotionPolicyCarriesADigest) {
  const std::string path = std::string(TANDEM_SOURCE_DIR) + "/models/locomotion.mlp";
  const std::string bytes = testing::read_all(path);
  ASSERT_TRUE(verified_payload(bytes, path).has_value());
  const MlpPolicy p = MlpPolicy::load(path);
  EXPECT_GT(p.obs_dim(), 0);
  EXPECT_GT(p.action_dim(), 0);
}

// Found by fuzz/fuzz_mlp: an empty field (here obs_mean of size 0) handed memcpy the null data() of an empty Eigen
// vector, undefined behaviour (UBSan under scripts/sanitize.sh); the file is only a truncated one.
TEST_F(MlpFileTest, AnEmptyFieldIsReadWithoutUndefinedBehaviour) {
  std::string payload("TANDEMLP");
  for (const std::int32_t v : {1, 0, 0, 0})  // version, layout_id length, activation, obs_mean size
    payload.append(reinterpret_cast<const char*>(&v), sizeof v);
  const std::string path = write("empty_field.mlp", with_digest_trailer(payload));
  const std::string msg = testing::user_error([&] { MlpPolicy::load(path); });
  EXPECT_NE(msg.find("is truncated at obs_denom"), std::string::npos) << msg;
}

TEST_F(MlpFileTest, NonFiniteValuesAreRefusedWhenLoaded) {
  const float nan = std::nanf(""), inf = INFINITY;
  const auto refused = [&](const std::string& name, const std::function<void(MlpPolicy&)>& spoil,
                           const std::string& part) {
    MlpPolicy p = tiny();
    spoil(p);
    p.save(file(name));  // saving checks only the shapes
    const std::string msg = testing::user_error([&] { MlpPolicy::load(file(name)); });
    EXPECT_NE(msg.find(part), std::string::npos) << name << ": " << msg;
    EXPECT_NE(msg.find(name), std::string::npos) << msg;
  };
  refused(
      "nan_weight.mlp", [&](MlpPolicy& p) { p.weights[1](0, 1) = nan; }, "layer 1's weights holds a non-finite");
  refused(
      "inf_bias.mlp", [&](MlpPolicy& p) { p.biases[0][1] = inf; }, "layer 0's biases holds a non-finite value");
  refused(
      "nan_mean.mlp", [&](MlpPolicy& p) { p.obs_mean[0] = nan; }, "obs_mean holds a non-finite value (entry 0");
  refused(
      "nan_denom.mlp", [&](MlpPolicy& p) { p.obs_denom[1] = nan; }, "obs_denom holds a non-finite");
  refused(
      "nan_clip.mlp", [&](MlpPolicy& p) { p.obs_clip = nan; }, "obs_clip must be a finite number > 0");
  refused(
      "zero_clip.mlp", [&](MlpPolicy& p) { p.obs_clip = 0.0f; }, "obs_clip must be a finite number > 0, got 0");
  refused(
      "inf_high.mlp", [&](MlpPolicy& p) { p.action_high[0] = inf; }, "action_high holds a non-finite value");
  refused(
      "inverted.mlp", [&](MlpPolicy& p) { std::swap(p.action_low[0], p.action_high[0]); },
      "action 0 has low 4 above high -2");
}

}  // namespace
}  // namespace tandem
