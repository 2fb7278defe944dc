#include "rl/ppo.h"

#include <gtest/gtest.h>

#include <cstdio>
#include "support/test_config.h"

namespace tandem {
namespace {

TEST(PolicyTiming, PrintsMicroseconds) {
  // The paper's [128, 128, 128] nets on one thread: with libgomp's default active wait, two torch threads on a
  // core shared with another process run a batch-512 forward ~30x slower, which would make this test slow.
  PpoConfig c = testing::paper_config().ppo;
  c.num_threads = 1;
  const PolicyTiming t = time_policy(313, 6, c, 100);
  std::printf(
      "[ timing ] obs 313, act 6, MLP [128,128,128], %d threads: raw forward b1 %.1f us, "
      "act_deterministic b1 %.1f us, raw forward b512 %.1f us, act b512 %.1f us\n",
      c.num_threads, t.raw_forward_us_b1, t.act_deterministic_us_b1, t.raw_forward_us_b512, t.act_us_b512);
  EXPECT_GT(t.raw_forward_us_b1, 0.0);
  EXPECT_GT(t.act_deterministic_us_b1, 0.0);
  EXPECT_GT(t.raw_forward_us_b512, 0.0);
  EXPECT_GT(t.act_us_b512, 0.0);
}

}  // namespace
}  // namespace tandem
