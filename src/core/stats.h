#pragma once
// Small statistics shared by the benchmarks and timing helpers.
#include <algorithm>
#include <vector>

namespace tandem {

/// The upper median of `v` (the element at size/2 once sorted); 0 for an empty vector.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace tandem
