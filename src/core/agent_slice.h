#pragma once
// One agent's share of a decentralized policy: index lists into the global observation and the joint action.
// Plain data in core/, so that env/ (which knows what the indices mean) and rl/ (which only uses them) can both
// name it without depending on each other.
#include <vector>

namespace tandem {

/// The entries of the global observation that form one agent's local observation, and the entries of the
/// joint action that agent outputs, both in the order the agent's actor sees and writes them.
struct AgentSlice {
  std::vector<int> obs_indices;
  std::vector<int> action_indices;
  bool operator==(const AgentSlice&) const = default;
};

}  // namespace tandem
