#pragma once
// Episode metrics of an evaluation: the Wilson score interval of a success rate and the SPL path-efficiency
// score of Anderson et al. 2018 ("On Evaluation of Embodied Navigation Agents"), SPL = mean_i S_i l_i / max(p_i,
// l_i) with S_i success, l_i the shortest route's length and p_i the path length of episode i.
#include <vector>

namespace tandem {

/// The normal quantile of a two-sided 95 % interval, Phi^-1(0.975).
inline constexpr double kZ95 = 1.959964;  // to the 7 digits every reported interval used

/// A closed interval [lo, hi] of a proportion, as fractions in [0, 1].
struct WilsonInterval {
  double lo = 0.0, hi = 1.0;
};

/// The Wilson score interval of `successes` out of `trials` at normal quantile `z`: (p + z^2/2n -+ z sqrt(p(1-p)/n
/// + z^2/4n^2)) / (1 + z^2/n) with p = successes / trials, clamped to [0, 1]; [0, 1] for no trials.
WilsonInterval wilson_interval(int successes, int trials, double z = kZ95);

/// One episode's SPL term S l / max(p, l): 0 when not a success, 1 when shortest == path == 0, NaN when the
/// shortest length is NaN (no route: the episode says nothing about efficiency).
double spl_term(bool success, double shortest, double path);

/// The mean of SPL terms ignoring NaN ones; NaN when there is none that is not NaN.
double mean_spl(const std::vector<double>& terms);

}  // namespace tandem
