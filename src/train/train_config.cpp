#include "train/train_config.h"

#include <fmt/format.h>

#include <cmath>

#include "core/yaml_reader.h"

namespace tandem {

TrainConfig read_train(const YamlMap& m) {
  TrainConfig c;
  c.max_iterations = m.integer("max_iterations", Bound::closed(1, 1000000));
  c.save_interval = m.integer("save_interval", Bound::closed(1, 1000000));
  c.distributed_timeout_s = m.number("distributed_timeout_s", Bound::left_open(0.0, 3600.0));
  m.finish();
  return c;
}

}  // namespace tandem
