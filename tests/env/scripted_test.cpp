#include "env/scripted.h"

#include <gtest/gtest.h>

namespace tandem {
namespace {

TEST(RigidBodyAction, DistributesTheObjectTwistToTheMounts) {
  // L = 2: base 1 at (0, -1), base 2 at (0, 1). Twist (0.2, 0.1, 0.3): v_i = (0.2 - 0.3 y_i, 0.1).
  const auto a = rigid_body_action({0.2, 0.1, 0.3}, 2.0, 0.1, -0.2, 0.5);
  EXPECT_NEAR(a[0], 0.5, 1e-12);
  EXPECT_NEAR(a[1], 0.1, 1e-12);
  EXPECT_NEAR(a[2], 0.3 - 0.05, 1e-12);
  EXPECT_NEAR(a[3], -0.1, 1e-12);
  EXPECT_NEAR(a[4], 0.1, 1e-12);
  EXPECT_NEAR(a[5], 0.3 + 0.1, 1e-12);
}

}  // namespace
}  // namespace tandem
