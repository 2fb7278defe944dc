#include "rl/ppo_config.h"

#include <fmt/format.h>

#include <cmath>

#include "core/error.h"
#include "core/yaml_reader.h"

namespace tandem {

namespace {

/// A mode and its YAML name; each mode's table lists the choices in the order error messages name them.
template <class Mode>
struct Named {
  Mode mode;
  const char* name;
};

constexpr Named<LrSchedule> kSchedules[] = {{LrSchedule::kAdaptive, "adaptive"}, {LrSchedule::kFixed, "fixed"}};
constexpr Named<ActionDistribution> kDistributions[] = {{ActionDistribution::kClipped, "clipped"},
                                                        {ActionDistribution::kSquashed, "squashed"}};
constexpr Named<Activation> kActivations[] = {
    {Activation::kElu, "elu"}, {Activation::kRelu, "relu"}, {Activation::kTanh, "tanh"}};

template <class Mode, std::size_t N>
const char* name_of(const Named<Mode> (&names)[N], Mode mode) {
  for (const Named<Mode>& n : names)
    if (n.mode == mode) return n.name;
  panic("ppo config: unnamed mode " + std::to_string(static_cast<int>(mode)));
}

template <class Mode, std::size_t N>
std::optional<Mode> mode_named(const Named<Mode> (&names)[N], const std::string& name) {
  for (const Named<Mode>& n : names)
    if (name == n.name) return n.mode;
  return std::nullopt;
}

/// The mode that `key` names, one of `names` (another name is a UserError naming file, line and key).
template <class Mode, std::size_t N>
Mode read_mode(const YamlMap& m, const std::string& key, const Named<Mode> (&names)[N]) {
  std::vector<std::string> choices;
  for (const Named<Mode>& n : names) choices.emplace_back(n.name);
  return *mode_named(names, m.text(key, choices));
}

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

const char* to_string(LrSchedule schedule) { return name_of(kSchedules, schedule); }
const char* to_string(ActionDistribution distribution) { return name_of(kDistributions, distribution); }
const char* to_string(Activation activation) { return name_of(kActivations, activation); }

std::optional<LrSchedule> parse_lr_schedule(const std::string& name) { return mode_named(kSchedules, name); }
std::optional<ActionDistribution> parse_action_distribution(const std::string& name) {
  return mode_named(kDistributions, name);
}
std::optional<Activation> parse_activation(const std::string& name) { return mode_named(kActivations, name); }

PpoConfig read_ppo(const YamlMap& m) {
  PpoConfig c;
  c.num_steps_per_env = m.integer("num_steps_per_env", Bound::closed(1, 10000));
  c.num_learning_epochs = m.integer("num_learning_epochs", Bound::closed(1, 1000));
  c.num_mini_batches = m.integer("num_mini_batches", Bound::closed(1, 10000));
  c.clip_param = m.number("clip_param", Bound::left_open(0.0, 10.0));
  c.gamma = m.number("gamma", Bound{0.0, 1.0, false, false});
  c.lam = m.number("lam", Bound::closed(0.0, 1.0));
  c.value_loss_coef = m.number("value_loss_coef", Bound::closed(0.0, 1000.0));
  c.use_clipped_value_loss = m.boolean("use_clipped_value_loss");
  c.entropy_coef = m.number("entropy_coef", Bound::closed(0.0, 1000.0));
  c.learning_rate = m.number("learning_rate", Bound::left_open(0.0, 1.0));
  c.schedule = read_mode(m, "schedule", kSchedules);
  c.desired_kl = m.number("desired_kl", Bound::left_open(0.0, 10.0));
  c.lr_min = m.number("lr_min", Bound::left_open(0.0, 1.0));
  c.lr_max = m.number("lr_max", Bound::left_open(0.0, 1.0));
  require_order(m, "lr_min", c.lr_min, "lr_max", c.lr_max);
  c.max_grad_norm = m.number("max_grad_norm", Bound::left_open(0.0, 1000000.0));
  c.critic_warmup_iterations = m.integer("critic_warmup_iterations", Bound::closed(0, 1000000));
  c.action_distribution = read_mode(m, "action_distribution", kDistributions);
  c.init_noise_std = m.number("init_noise_std", Bound::left_open(0.0, 100.0));
  c.min_log_std = m.number("min_log_std", Bound::closed(-20.0, 5.0));
  c.max_log_std = m.number("max_log_std", Bound::closed(-20.0, 5.0));
  require_order(m, "min_log_std", c.min_log_std, "max_log_std", c.max_log_std);
  c.actor_hidden_dims = read_dims(m, "actor_hidden_dims");
  c.critic_hidden_dims = read_dims(m, "critic_hidden_dims");
  c.activation = read_mode(m, "activation", kActivations);
  c.normalize_observations = m.boolean("normalize_observations");
  c.value_normalization = m.boolean("value_normalization");
  c.value_normalization_beta = m.number("value_normalization_beta", Bound{0.0, 1.0, true, true});
  c.symmetry_augmentation = m.boolean("symmetry_augmentation");
  c.mirror_loss_coef = m.number("mirror_loss_coef", Bound::closed(0.0, 1000.0));
  c.num_threads = m.integer("num_threads", Bound::closed(1, 256));
  m.finish();
  return c;
}

}  // namespace tandem
