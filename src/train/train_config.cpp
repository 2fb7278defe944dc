#include "train/train_config.h"

#include "core/yaml_reader.h"

namespace tandem {

TrainConfig read_train(const YamlMap& m) {
  TrainConfig c;
  TANDEM_TRAIN_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

std::vector<ConfigKeyDoc> train_keys() { return {TANDEM_TRAIN_KEYS(TANDEM_CONFIG_DOC)}; }

}  // namespace tandem
