#include "eval/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"

namespace tandem {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(WilsonInterval, HandComputedOracles) {
  // z = 1.959964, z^2 = 3.841459. With p = s/n: centre c = (p + z^2/2n) / (1 + z^2/n),
  // half width h = z / (1 + z^2/n) * sqrt(p(1-p)/n + z^2/4n^2).
  // 0/10: p = 0, so c = h = (z^2/20) / 1.384146 = 0.138766: [0, z^2/(n+z^2)] = [0, 3.841459/13.841459] = [0, 0.277533].
  WilsonInterval w = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(w.lo, 0.0);
  EXPECT_NEAR(w.hi, 0.277533, 1e-6);
  // 10/10: the mirror image, [n/(n+z^2), 1] = [10/13.841459, 1] = [0.722467, 1].
  w = wilson_interval(10, 10);
  EXPECT_NEAR(w.lo, 0.722467, 1e-6);
  EXPECT_DOUBLE_EQ(w.hi, 1.0);
  // 5/10: c = 0.5; h = 1.959964/1.384146 * sqrt(0.025 + 0.009604) = 1.416010 * 0.186020 = 0.263407.
  w = wilson_interval(5, 10);
  EXPECT_NEAR(w.lo, 0.236593, 1e-6);
  EXPECT_NEAR(w.hi, 0.763407, 1e-6);
  // 95/100: 1 + z^2/n = 1.038415; c = (0.95 + 0.019207) / 1.038415 = 0.933353;
  // h = 1.887455 * sqrt(0.000475 + 0.000096) = 1.887455 * 0.023896 = 0.045103.
  w = wilson_interval(95, 100);
  EXPECT_NEAR(w.lo, 0.888250, 1e-6);
  EXPECT_NEAR(w.hi, 0.978456, 1e-6);
  // 99/100: c = (0.99 + 0.019207) / 1.038415 = 0.971873; h = 1.887455 * sqrt(0.000099 + 0.000096) = 0.026359:
  // [0.945514, 0.998233], the report's "99% [94.6, 99.8]".
  w = wilson_interval(99, 100);
  EXPECT_NEAR(w.lo, 0.945514, 1e-6);
  EXPECT_NEAR(w.hi, 0.998233, 1e-6);
  // No trials: no information.
  w = wilson_interval(0, 0);
  EXPECT_DOUBLE_EQ(w.lo, 0.0);
  EXPECT_DOUBLE_EQ(w.hi, 1.0);
  // A wider quantile widens the interval.
  EXPECT_LT(wilson_interval(5, 10, 2.575829).lo, 0.236593);
}

TEST(WilsonInterval, AQuantileThatIsNotPositiveIsAUserError) {
  EXPECT_THROW(wilson_interval(5, 10, 0.0), UserError);
  EXPECT_THROW(wilson_interval(5, 10, kNaN), UserError);
}

TEST(Metrics, SplTermSuccessFailureAndShortPaths) {
  EXPECT_DOUBLE_EQ(spl_term(true, 8.0, 10.0), 0.8);   // 8 / max(10, 8)
  EXPECT_DOUBLE_EQ(spl_term(true, 8.0, 8.0), 1.0);    // the shortest path itself
  EXPECT_DOUBLE_EQ(spl_term(true, 8.0, 7.5), 1.0);    // shorter than the planner's shortest: capped at 1
  EXPECT_DOUBLE_EQ(spl_term(false, 8.0, 10.0), 0.0);  // a failure scores 0 however short its path
  EXPECT_DOUBLE_EQ(spl_term(false, 8.0, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(spl_term(true, 0.0, 0.0), 1.0);  // started at the goal
  EXPECT_DOUBLE_EQ(spl_term(true, 0.0, 2.0), 0.0);
  EXPECT_TRUE(std::isnan(spl_term(true, kNaN, 10.0)));  // no route: no efficiency
  EXPECT_TRUE(std::isnan(spl_term(false, kNaN, 10.0)));
}

TEST(Metrics, MeanSplIgnoresNaNTerms) {
  EXPECT_DOUBLE_EQ(mean_spl({1.0, 0.5, 0.0}), 0.5);
  EXPECT_DOUBLE_EQ(mean_spl({0.8, kNaN, 0.4}), 0.6);  // (0.8 + 0.4) / 2
  EXPECT_TRUE(std::isnan(mean_spl({kNaN, kNaN})));
  EXPECT_TRUE(std::isnan(mean_spl({})));
  // A whole evaluation: SPL = mean of S l / max(p, l) = (8/10 + 0 + 8/8) / 3 = 0.6.
  EXPECT_NEAR(mean_spl({spl_term(true, 8.0, 10.0), spl_term(false, 8.0, 4.0), spl_term(true, 8.0, 6.0)}), 0.6, 1e-12);
}

}  // namespace
}  // namespace tandem
