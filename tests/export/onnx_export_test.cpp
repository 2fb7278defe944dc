#include "export/onnx_export.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "support/files.h"

// What ONNX Runtime computes from these graphs is checked against tandem's actions by the CTest test onnx_runtime
// (tests/export/onnx_runtime.sh); here: the model's structure, its checks and its errors.
namespace tandem {
namespace {

/// in -> 3 (ELU) -> out, a normaliser and an action range [-0.5, 0.5].
MlpPolicy actor(int in, int out, float seed) {
  MlpPolicy p;
  Eigen::MatrixXf w0(3, in), w1(out, 3);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < in; ++c) w0(r, c) = seed + 0.1f * r - 0.05f * c;
  for (int r = 0; r < out; ++r)
    for (int c = 0; c < 3; ++c) w1(r, c) = 0.2f * r - 0.1f * c;
  p.weights = {w0, w1};
  p.biases = {Eigen::VectorXf::Constant(3, 0.1f), Eigen::VectorXf::Zero(out)};
  p.obs_mean = Eigen::VectorXf::Constant(in, 0.5f);
  p.obs_denom = Eigen::VectorXf::Constant(in, 2.0f);
  p.action_low = Eigen::VectorXf::Constant(out, -0.5f);
  p.action_high = Eigen::VectorXf::Constant(out, 0.5f);
  p.layout_id = "test";
  return p;
}

OnnxPolicy centralized() {
  OnnxPolicy g;
  g.obs_dim = 4;
  g.action_dim = 2;
  g.actors = {actor(4, 2, 0.3f)};
  g.clamp_low = {-0.4f, -0.4f};
  g.clamp_high = {0.4f, 0.4f};
  g.metadata = {{"tandem.obs_dim", "4"}, {"tandem.policy", "ppo"}};
  return g;
}

/// Two agents of 3 observations (index 0 shared) and one action each, agent 1 writing action 1.
OnnxPolicy decentralized() {
  OnnxPolicy g = centralized();
  g.actors = {actor(3, 1, 0.3f), actor(3, 1, 0.3f)};
  g.actors[1].biases[0][0] = 0.7f;  // the folded one-hot: the first bias differs, the rest is shared
  g.agents = {AgentSlice{{0, 1, 2}, {1}}, AgentSlice{{0, 3, 2}, {0}}};
  return g;
}

TEST(OnnxExport, CentralizedModelNamesInputOutputOpsetAndMetadata) {
  const OnnxModelSummary s = summarize_onnx_model(onnx_model_bytes(centralized()));
  EXPECT_EQ(s.input, "obs");
  EXPECT_EQ(s.output, "actions");
  EXPECT_EQ(s.obs_dim, 4);
  EXPECT_EQ(s.action_dim, 2);
  EXPECT_EQ(s.batch_dim, "batch");
  EXPECT_EQ(s.opset, kOnnxOpset);
  EXPECT_EQ(s.ir_version, kOnnxIrVersion);
  // Sub, Div, Clip, Gemm, Elu, Gemm, Tanh, Add, Mul, Mul, Add, Max, Min.
  EXPECT_EQ(s.nodes, 13u);
  ASSERT_EQ(s.metadata.size(), 2u);
  EXPECT_EQ(s.metadata[0], std::make_pair(std::string("tandem.obs_dim"), std::string("4")));
  EXPECT_EQ(s.metadata[1].first, "tandem.policy");
}

TEST(OnnxExport, DecentralizedModelGathersAgentsAndSharesIdenticalLayers) {
  const OnnxModelSummary c = summarize_onnx_model(onnx_model_bytes(centralized()));
  const OnnxModelSummary d = summarize_onnx_model(onnx_model_bytes(decentralized()));
  EXPECT_EQ(d.obs_dim, 4);
  EXPECT_EQ(d.action_dim, 2);
  // Per agent a Gather and the 11 actor nodes; then Concat, the Gather into the joint order, Max, Min.
  EXPECT_EQ(d.nodes, 2u * 12u + 4u);
  // Per agent its indices and first bias; everything else once: mean, denom, clip bounds, W0, W1, b1, one, half,
  // range, low; then the joint order and the clamp's two bounds.
  EXPECT_EQ(d.initializers, 2u * 2u + 11u + 3u);
  EXPECT_GT(d.initializers, c.initializers);
}

TEST(OnnxExport, ProblemsAreNamed) {
  EXPECT_EQ(onnx_policy_problem(centralized()), "");
  EXPECT_EQ(onnx_policy_problem(decentralized()), "");
  OnnxPolicy g = centralized();
  g.obs_dim = 5;
  EXPECT_NE(onnx_policy_problem(g).find("maps 4 -> 2"), std::string::npos);
  g = centralized();
  g.metadata.push_back({"tandem.policy", "again"});
  EXPECT_NE(onnx_policy_problem(g).find("appears twice"), std::string::npos);
  g = centralized();
  g.clamp_low = {0.5f, 0.0f};
  EXPECT_NE(onnx_policy_problem(g).find("not a finite range"), std::string::npos);
  g = decentralized();
  g.agents[1].action_indices = {1};
  EXPECT_NE(onnx_policy_problem(g).find("written by 0 agents, not one"), std::string::npos);
  g = decentralized();
  g.agents[0].obs_indices[2] = 4;
  EXPECT_NE(onnx_policy_problem(g).find("observes index 4"), std::string::npos);
  g = centralized();
  g.actors[0].weights[1](0, 0) = NAN;
  EXPECT_NE(onnx_policy_problem(g).find("not finite"), std::string::npos);
  EXPECT_THROW(onnx_model_bytes(g), UserError);
}

class OnnxExportFiles : public testing::TempDirTest {
 protected:
  OnnxExportFiles() : TempDirTest("onnx_export") {}
};

TEST_F(OnnxExportFiles, SaveWritesTheModelAndAnUnwritablePathLeavesNothing) {
  const std::string ok = file("policy.onnx");
  save_onnx_policy(centralized(), ok);
  EXPECT_EQ(testing::read_all(ok), onnx_model_bytes(centralized()));
  const std::string bad = file("missing_dir/policy.onnx");
  EXPECT_THROW(save_onnx_policy(centralized(), bad), UserError);
  EXPECT_FALSE(std::filesystem::exists(bad));
  EXPECT_FALSE(std::filesystem::exists(bad + ".tmp"));
}

TEST(OnnxExport, BytesThatAreNoModelAreAUserError) {
  EXPECT_THROW(summarize_onnx_model("\xff\xff\xff not a protobuf"), UserError);
}

}  // namespace
}  // namespace tandem
