#include "paths/path_config.h"

#include <fmt/format.h>

#include "core/yaml_reader.h"

namespace tandem {

PathConfig read_paths(const YamlMap& m) {
  PathConfig c;
  TANDEM_PATH_KEYS(TANDEM_CONFIG_READ)
  require_order(m, "l_min", c.l_min, "l_max", c.l_max);
  if (c.tight_goal_prob > 0.0) {
    if (c.tight_goal_clearance >= c.d_s_wp)
      m.fail("tight_goal_clearance",
             fmt::format("must be < d_s_wp = {} with tight_goal_prob > 0, got {}", c.d_s_wp, c.tight_goal_clearance));
    if (c.tight_goal_reach <= 2.0 * c.R_wp)
      m.fail("tight_goal_reach",
             fmt::format("must be > 2 R_wp = {} with tight_goal_prob > 0, got {}", 2.0 * c.R_wp, c.tight_goal_reach));
  }
  m.finish();
  return c;
}

std::vector<ConfigKeyDoc> path_keys() { return {TANDEM_PATH_KEYS(TANDEM_CONFIG_DOC)}; }

}  // namespace tandem
