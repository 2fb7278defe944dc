#include "eval/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/error.h"

namespace tandem {

WilsonInterval wilson_interval(int successes, int trials, double z) {
  TANDEM_CHECK(trials >= 0 && successes >= 0 && successes <= trials, "wilson_interval needs 0 <= successes <= trials");
  if (!(std::isfinite(z) && z > 0.0)) throw UserError(fmt::format("wilson_interval: z {} must be > 0", z));
  if (trials == 0) return {0.0, 1.0};
  const double n = trials, p = successes / n, z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // At p = 0 (p = 1) the lower (upper) end is 0 (1) up to rounding.
  return {successes == 0 ? 0.0 : std::max(0.0, centre - half),
          successes == trials ? 1.0 : std::min(1.0, centre + half)};
}

double spl_term(bool success, double shortest, double path) {
  if (std::isnan(shortest)) return std::numeric_limits<double>::quiet_NaN();
  TANDEM_CHECK(std::isfinite(shortest) && shortest >= 0.0, "spl_term needs a shortest length >= 0 or NaN");
  if (!success) return 0.0;
  TANDEM_CHECK(std::isfinite(path) && path >= 0.0, "spl_term needs a successful episode's path length >= 0");
  const double longer = std::max(path, shortest);
  return longer == 0.0 ? 1.0 : shortest / longer;
}

double mean_spl(const std::vector<double>& terms) {
  double sum = 0.0;
  int n = 0;
  for (const double t : terms)
    if (!std::isnan(t)) {
      sum += t;
      ++n;
    }
  return n == 0 ? std::numeric_limits<double>::quiet_NaN() : sum / n;
}

}  // namespace tandem
