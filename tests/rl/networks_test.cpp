#include "rl/networks.h"

#include <gtest/gtest.h>

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>

namespace tandem {
namespace {

TEST(Networks, ModesByName) {
  // The YAML's and the checkpoint header's names, each read back as its mode.
  for (const Activation a : {Activation::kElu, Activation::kRelu, Activation::kTanh})
    EXPECT_EQ(parse_activation(to_string(a)), a) << to_string(a);
  EXPECT_STREQ(to_string(Activation::kRelu), "relu");
  EXPECT_FALSE(parse_activation("sigmoid"));
  for (const ActionDistribution d : {ActionDistribution::kClipped, ActionDistribution::kSquashed})
    EXPECT_EQ(parse_action_distribution(to_string(d)), d) << to_string(d);
  EXPECT_STREQ(to_string(ActionDistribution::kClipped), "clipped");
  EXPECT_FALSE(parse_action_distribution("beta"));
  for (const LrSchedule s : {LrSchedule::kAdaptive, LrSchedule::kFixed})
    EXPECT_EQ(parse_lr_schedule(to_string(s)), s) << to_string(s);
  EXPECT_STREQ(to_string(LrSchedule::kAdaptive), "adaptive");
  EXPECT_FALSE(parse_lr_schedule("cosine"));
}

TEST(Networks, MlpLayersAreNamedInOrderAndActivatedBetweenLayers) {
  Mlp net(5, std::vector<int>{8, 4}, 3, Activation::kRelu);
  ASSERT_EQ(net->layers.size(), 3u);
  // The names are checkpoint keys (actor.linear0.weight, ...).
  std::vector<std::string> names;
  for (const auto& p : net->named_parameters()) names.push_back(p.key());
  EXPECT_EQ(names, (std::vector<std::string>{"linear0.weight", "linear0.bias", "linear1.weight", "linear1.bias",
                                             "linear2.weight", "linear2.bias"}));
  EXPECT_EQ(net->layers[0]->weight.sizes(), (std::vector<int64_t>{8, 5}));
  EXPECT_EQ(net->layers[2]->weight.sizes(), (std::vector<int64_t>{3, 4}));
  // forward = L2(relu(L1(relu(L0 x)))), no activation after the last layer.
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::randn({2, 5});
  torch::Tensor want = x;
  for (std::size_t i = 0; i < 3; ++i) {
    want = torch::matmul(want, net->layers[i]->weight.t()) + net->layers[i]->bias;
    if (i < 2) want = torch::relu(want);
  }
  EXPECT_TRUE(torch::allclose(net->forward(x), want));
}

TEST(Networks, InitIsSeededDefaultUniformWithAnOrthogonalHead) {
  const auto make = [](std::uint64_t seed) {
    at::Generator gen = at::detail::createCPUGenerator(seed);
    Mlp net(16, std::vector<int>{32}, 6, Activation::kElu);
    init_mlp(net, kActorHeadGain, /*orthogonal_head=*/true, gen);
    return net;
  };
  const Mlp a = make(3), b = make(3), c = make(4);
  EXPECT_TRUE(torch::equal(a->layers[0]->weight, b->layers[0]->weight));
  EXPECT_TRUE(torch::equal(a->layers[1]->weight, b->layers[1]->weight));
  EXPECT_FALSE(torch::equal(a->layers[0]->weight, c->layers[0]->weight));
  // Hidden layer: U(+-1/sqrt(fan_in)) for weights and bias.
  const double bound = 1.0 / std::sqrt(16.0);
  EXPECT_LE(a->layers[0]->weight.abs().max().item<double>(), bound);
  EXPECT_LE(a->layers[0]->bias.abs().max().item<double>(), bound);
  EXPECT_GT(a->layers[0]->bias.abs().max().item<double>(), 0.0);
  // Head, 6 x 32: orthonormal rows scaled by the gain, zero bias.
  const torch::Tensor w = a->layers[1]->weight;
  const torch::Tensor gram = torch::matmul(w, w.t()) / (kActorHeadGain * kActorHeadGain);
  EXPECT_TRUE(torch::allclose(gram, torch::eye(6), 1e-4, 1e-5));
  EXPECT_EQ(a->layers[1]->bias.abs().max().item<double>(), 0.0);
  // Without the orthogonal head every layer gets the default init.
  at::Generator gen = at::detail::createCPUGenerator(3);
  Mlp plain(16, std::vector<int>{32}, 6, Activation::kElu);
  init_mlp(plain, 0.0, /*orthogonal_head=*/false, gen);
  EXPECT_GT(plain->layers[1]->bias.abs().max().item<double>(), 0.0);
}

TEST(Networks, ExportedLayersAreTheNetsWeights) {
  at::Generator gen = at::detail::createCPUGenerator(1);
  Mlp net(3, std::vector<int>{4}, 2, Activation::kTanh);
  init_mlp(net, kActorHeadGain, true, gen);
  MlpPolicy p;
  export_layers(net, p);
  EXPECT_EQ(p.activation, MlpPolicy::Activation::kTanh);
  ASSERT_EQ(p.weights.size(), 2u);
  ASSERT_EQ(p.biases.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const torch::Tensor w = net->layers[i]->weight;
    ASSERT_EQ(p.weights[i].rows(), w.size(0));
    ASSERT_EQ(p.weights[i].cols(), w.size(1));
    for (int r = 0; r < w.size(0); ++r) {
      for (int c = 0; c < w.size(1); ++c) EXPECT_EQ(p.weights[i](r, c), w[r][c].item<float>());
      EXPECT_EQ(p.biases[i][r], net->layers[i]->bias[r].item<float>());
    }
  }
}

}  // namespace
}  // namespace tandem
