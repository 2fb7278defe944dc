#include "paths/path_config.h"

#include "core/yaml_reader.h"

namespace tandem {

PathConfig read_paths(const YamlMap& m) {
  PathConfig c;
  TANDEM_PATH_KEYS(TANDEM_CONFIG_READ)
  require_order(m, "l_min", c.l_min, "l_max", c.l_max);
  m.finish();
  return c;
}

std::vector<ConfigKeyDoc> path_keys() { return {TANDEM_PATH_KEYS(TANDEM_CONFIG_DOC)}; }

}  // namespace tandem
