#include "planner/planner_config.h"

#include "core/yaml_reader.h"

namespace tandem {

namespace {

PlannerConfig::Route read_route(const YamlMap& m) {
  PlannerConfig::Route c;
  TANDEM_PLANNER_ROUTE_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

}  // namespace

PlannerConfig read_planner(const YamlMap& m) {
  PlannerConfig c;
  TANDEM_PLANNER_KEYS(TANDEM_CONFIG_READ)
  c.route = read_route(m.map("route"));
  m.finish();
  return c;
}

std::vector<ConfigKeyDoc> planner_keys() {
  std::vector<ConfigKeyDoc> keys = {TANDEM_PLANNER_KEYS(TANDEM_CONFIG_DOC)};
  append_keys(keys, "route.", {TANDEM_PLANNER_ROUTE_KEYS(TANDEM_CONFIG_DOC)});
  return keys;
}

}  // namespace tandem
