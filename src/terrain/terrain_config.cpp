#include "terrain/terrain_config.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/yaml_reader.h"

namespace tandem {

namespace {

PassageConfig read_passages(const YamlMap& m, int N_C) {
  PassageConfig c;
  TANDEM_PASSAGE_KEYS(TANDEM_CONFIG_READ)
  require_order(m, "gap_min", c.gap_min, "gap_max", c.gap_max);
  if (c.elbow_lateral_offset >= 0.5 * c.elbow_width[0])
    m.fail("elbow_lateral_offset", fmt::format("must be below half the narrowest elbow_width ({}), got {}",
                                               0.5 * c.elbow_width[0], c.elbow_lateral_offset));
  if (c.bay_prob > 0.0 && c.bay_goal_depth[1] >= c.bay_depth[0])
    m.fail("bay_goal_depth", fmt::format("must lie inside the shallowest bay (below bay_depth's {}), got up to {}",
                                         c.bay_depth[0], c.bay_goal_depth[1]));
  m.finish();
  return c;
}

}  // namespace

TerrainReliefConfig read_terrain_relief(const YamlMap& m) {
  TerrainReliefConfig c;
  TANDEM_TERRAIN_RELIEF_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

TerrainConfig read_terrain(const YamlMap& m) {
  TerrainConfig c;
  TANDEM_TERRAIN_KEYS(TANDEM_CONFIG_READ)
  require_order(m, "s_min", c.s_min, "s_max", c.s_max);
  if (c.sub_terrain_size < 2.0 * c.s_max)
    m.fail("sub_terrain_size", fmt::format("must be >= 2 * s_max ({}), got {}", 2.0 * c.s_max, c.sub_terrain_size));
  // Work budget: the height grid and its distance field cover the whole curriculum (8 bytes per cell each).
  const double cells = (c.N_C * c.sub_terrain_size + 2.0 * c.border) * (c.rows * c.sub_terrain_size + 2.0 * c.border) /
                       (c.grid_resolution * c.grid_resolution);
  if (cells > kMaxTerrainCells)
    m.fail("grid_resolution",
           fmt::format("gives a {:.3g}-cell grid for N_C x rows = {} x {} sub-terrains of {} m, more "
                       "than the {:.3g} cells allowed; coarsen it or shrink the curriculum",
                       cells, c.N_C, c.rows, c.sub_terrain_size, kMaxTerrainCells));
  const double densest = std::max(c.D_max, c.dense_prob > 0.0 ? c.dense_D[1] : 0.0);
  const double most_boxes = c.N_C * c.rows * c.sub_terrain_size * c.sub_terrain_size * densest / (c.s_min * c.s_min);
  if (most_boxes > kMaxTerrainBoxes)
    m.fail("s_min",
           fmt::format("lets the curriculum hold up to {:.3g} boxes (occupancy {} of {} x {} sub-terrains of {} m), "
                       "more than the {:.3g} allowed; raise s_min or shrink the curriculum",
                       most_boxes, densest, c.N_C, c.rows, c.sub_terrain_size, kMaxTerrainBoxes));
  c.passages = read_passages(m.map("passages"), c.N_C);
  c.relief = read_terrain_relief(m.map("relief"));
  const double widest_gap = std::max(c.passages.gap_max, c.passages.narrow_gap[1]);
  if (c.passages.centre_jitter + 0.5 * widest_gap + c.passages.wall_length[1] > c.sub_terrain_size)
    m.map("passages").fail("wall_length", fmt::format("gate does not fit a {} m sub-terrain", c.sub_terrain_size));
  m.finish();
  return c;
}

std::vector<ConfigKeyDoc> terrain_keys() {
  std::vector<ConfigKeyDoc> keys = {TANDEM_TERRAIN_KEYS(TANDEM_CONFIG_DOC)};
  append_keys(keys, "passages.", {TANDEM_PASSAGE_KEYS(TANDEM_CONFIG_DOC)});
  append_keys(keys, "relief.", {TANDEM_TERRAIN_RELIEF_KEYS(TANDEM_CONFIG_DOC)});
  return keys;
}

}  // namespace tandem
