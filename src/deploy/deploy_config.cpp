#include "deploy/deploy_config.h"

#include "core/yaml_reader.h"

namespace tandem {

namespace {

DeployMapConfig read_map(const YamlMap& m) {
  DeployMapConfig c;
  TANDEM_DEPLOY_MAP_KEYS(TANDEM_CONFIG_READ)
  if (c.size / c.resolution > 2000.0)
    m.fail("resolution", "gives more than 2000 x 2000 cells per map; raise it or shrink map.size");
  m.finish();
  return c;
}

DeploySensingConfig read_sensing(const YamlMap& m) {
  DeploySensingConfig c;
  TANDEM_DEPLOY_SENSING_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

DeployJoystickConfig read_joystick(const YamlMap& m) {
  DeployJoystickConfig c;
  TANDEM_DEPLOY_JOYSTICK_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

}  // namespace

DeployConfig read_deploy(const YamlMap& m) {
  DeployConfig c;
  TANDEM_DEPLOY_KEYS(TANDEM_CONFIG_READ)
  c.map = read_map(m.map("map"));
  c.joystick = read_joystick(m.map("joystick"));
  c.sensing = read_sensing(m.map("sensing"));
  m.finish();
  return c;
}

std::vector<ConfigKeyDoc> deploy_keys() {
  std::vector<ConfigKeyDoc> keys = {TANDEM_DEPLOY_KEYS(TANDEM_CONFIG_DOC)};
  append_keys(keys, "map.", {TANDEM_DEPLOY_MAP_KEYS(TANDEM_CONFIG_DOC)});
  append_keys(keys, "joystick.", {TANDEM_DEPLOY_JOYSTICK_KEYS(TANDEM_CONFIG_DOC)});
  append_keys(keys, "sensing.", {TANDEM_DEPLOY_SENSING_KEYS(TANDEM_CONFIG_DOC)});
  return keys;
}

}  // namespace tandem
