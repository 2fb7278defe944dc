#include "render/render_config.h"

#include "core/yaml_reader.h"

namespace tandem {

RenderConfig read_render(const YamlMap& m) {
  RenderConfig c;
  TANDEM_RENDER_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

std::vector<ConfigKeyDoc> render_keys() { return {TANDEM_RENDER_KEYS(TANDEM_CONFIG_DOC)}; }

}  // namespace tandem
