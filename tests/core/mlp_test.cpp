#include "core/mlp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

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

}  // namespace
}  // namespace tandem
