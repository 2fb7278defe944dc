#pragma once
// A signed permutation of a flat vector, out[i] = sign[i] * in[index[i]]: the form of the task's mirror maps
// (reflection about the object's x-axis with the agents swapped) on observations and actions. Plain data in
// core/, so that env/ (which knows the layout) writes it and rl/ (which only applies it) reads it.
#include <cstddef>
#include <vector>

#include "core/error.h"

namespace tandem {

/// out[i] = sign[i] * in[index[i]]; empty means "no map".
struct SignedPermutation {
  std::vector<int> index;
  std::vector<float> sign;

  bool empty() const { return index.empty(); }
  int size() const { return static_cast<int>(index.size()); }
  /// Applies the map to `n` rows of size() entries each (in and out must not overlap).
  void apply(const float* in, float* out, int n = 1) const {
    const std::size_t d = index.size();
    for (int r = 0; r < n; ++r)
      for (std::size_t i = 0; i < d; ++i) out[r * d + i] = sign[i] * in[r * d + static_cast<std::size_t>(index[i])];
  }
  /// True when applying the map twice gives the identity (a reflection must be an involution).
  bool is_involution() const {
    for (std::size_t i = 0; i < index.size(); ++i) {
      const auto j = static_cast<std::size_t>(index[i]);
      if (j >= index.size() || static_cast<std::size_t>(index[j]) != i || sign[i] * sign[j] != 1.0f) return false;
    }
    return true;
  }
};

}  // namespace tandem
