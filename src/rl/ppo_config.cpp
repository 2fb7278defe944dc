#include "rl/ppo_config.h"

#include <fmt/format.h>

#include <cmath>

#include "core/error.h"
#include "core/yaml_reader.h"

namespace tandem {

namespace {

std::vector<int> read_dims(const YamlMap& m, const std::string& key) {
  std::vector<int> dims;
  for (double d : m.numbers(key, 0, Bound::closed(1, kMaxLayerWidth))) {
    if (d != static_cast<int>(d)) m.fail(key, fmt::format("must be whole layer sizes, got {}", d));
    dims.push_back(static_cast<int>(d));
  }
  if (dims.empty() || dims.size() > static_cast<std::size_t>(kMaxHiddenLayers))
    m.fail(key, fmt::format("must list 1 to {} hidden layers, got {}", kMaxHiddenLayers, dims.size()));
  return dims;
}

}  // namespace

const char* to_string(LrSchedule schedule) { return choice_name(kLrScheduleNames, schedule); }
const char* to_string(ActionDistribution distribution) { return choice_name(kActionDistributionNames, distribution); }
const char* to_string(Activation activation) { return choice_name(kActivationNames, activation); }

std::optional<LrSchedule> parse_lr_schedule(const std::string& name) { return choice_value(kLrScheduleNames, name); }
std::optional<ActionDistribution> parse_action_distribution(const std::string& name) {
  return choice_value(kActionDistributionNames, name);
}
std::optional<Activation> parse_activation(const std::string& name) { return choice_value(kActivationNames, name); }

PpoConfig read_ppo(const YamlMap& m) {
  PpoConfig c;
  TANDEM_PPO_KEYS(TANDEM_CONFIG_READ)
  require_order(m, "lr_min", c.lr_min, "lr_max", c.lr_max);
  require_order(m, "min_log_std", c.min_log_std, "max_log_std", c.max_log_std);
  c.actor_hidden_dims = read_dims(m, "actor_hidden_dims");
  c.critic_hidden_dims = read_dims(m, "critic_hidden_dims");
  m.finish();
  return c;
}

std::vector<ConfigKeyDoc> ppo_keys() {
  return {TANDEM_PPO_KEYS(TANDEM_CONFIG_DOC){"array", "actor_hidden_dims",
                                             "1 to kMaxHiddenLayers layers of 1 to kMaxLayerWidth units",
                                             "hidden layer widths of the actor"},
          {"array", "critic_hidden_dims", "1 to kMaxHiddenLayers layers of 1 to kMaxLayerWidth units",
           "... of the critic"}};
}

}  // namespace tandem
