#include "terrain/terrain_config.h"

#include <fmt/format.h>

#include <cmath>

#include "core/yaml_reader.h"

namespace tandem {

namespace {

PassageConfig read_passages(const YamlMap& m, int N_C) {
  PassageConfig c;
  c.first_level = m.integer("first_level", Bound::closed(0, N_C - 1));
  c.gap_max = m.number("gap_max", Bound::closed(0.5, 20.0));
  c.gap_min = m.number("gap_min", Bound::closed(0.5, 20.0));
  require_order(m, "gap_min", c.gap_min, "gap_max", c.gap_max);
  read_range(m, "wall_length", c.wall_length, Bound::closed(0.1, 20.0));
  read_range(m, "approach", c.approach, Bound::closed(0.1, 20.0));
  read_range(m, "exit", c.exit, Bound::closed(0.1, 20.0));
  c.approach_angle_deg = m.number("approach_angle_deg", Bound::closed(0.0, 80.0));
  c.lateral_offset = m.number("lateral_offset", Bound::closed(0.0, 5.0));
  c.centre_jitter = m.number("centre_jitter", Bound::closed(0.0, 10.0));
  c.gate_waypoint_prob = m.number("gate_waypoint_prob", Bound::closed(0.0, 1.0));
  c.turn_prob = m.number("turn_prob", Bound::closed(0.0, 1.0));
  read_range(m, "turn_deg", c.turn_deg, Bound::closed(0.0, 180.0));
  c.lane_clearance = m.number("lane_clearance", Bound::closed(0.0, 10.0));
  c.lanes_per_gate = m.integer("lanes_per_gate", Bound::closed(0, 100));
  c.chain_prob = m.number("chain_prob", Bound::closed(0.0, 1.0));
  // A first level at or past N_C means never (small test curricula keep the paper's file's value).
  c.chain_first_level = m.integer("chain_first_level", Bound::closed(0, kMaxLevels));
  read_range(m, "chain_spacing", c.chain_spacing, Bound::closed(1.0, 20.0));
  read_range(m, "chain_offset", c.chain_offset, Bound::closed(0.0, 10.0));
  c.chain_turn_deg = m.number("chain_turn_deg", Bound::closed(0.0, 80.0));
  m.finish();
  return c;
}

}  // namespace

TerrainConfig read_terrain(const YamlMap& m) {
  TerrainConfig c;
  c.layout = m.text("layout", {"random_boxes", "passages"}) == "passages" ? TerrainLayout::kPassages
                                                                          : TerrainLayout::kRandomBoxes;
  c.N_C = m.integer("N_C", Bound::closed(1, kMaxLevels));
  c.D_max = m.number("D_max", Bound::closed(0.0, 0.6));
  c.H_obs = m.number("H_obs", Bound::closed(0.05, 5.0));
  c.s_min = m.number("s_min", Bound::closed(0.2, 10.0));
  c.s_max = m.number("s_max", Bound::closed(0.2, 10.0));
  require_order(m, "s_min", c.s_min, "s_max", c.s_max);
  c.sub_terrain_size = m.number("sub_terrain_size", Bound::closed(2.0, 100.0));
  if (c.sub_terrain_size < 2.0 * c.s_max)
    m.fail("sub_terrain_size", fmt::format("must be >= 2 * s_max ({}), got {}", 2.0 * c.s_max, c.sub_terrain_size));
  c.rows = m.integer("rows", Bound::closed(1, 50));
  c.border = m.number("border", Bound::closed(0.0, 50.0));
  c.grid_resolution = m.number("grid_resolution", Bound::closed(0.02, 1.0));
  // Work budget: the height grid and its distance field cover the whole curriculum (8 bytes per cell each).
  const double cells = (c.N_C * c.sub_terrain_size + 2.0 * c.border) * (c.rows * c.sub_terrain_size + 2.0 * c.border) /
                       (c.grid_resolution * c.grid_resolution);
  if (cells > kMaxTerrainCells)
    m.fail("grid_resolution",
           fmt::format("gives a {:.3g}-cell grid for N_C x rows = {} x {} sub-terrains of {} m, more "
                       "than the {:.3g} cells allowed; coarsen it or shrink the curriculum",
                       cells, c.N_C, c.rows, c.sub_terrain_size, kMaxTerrainCells));
  const double most_boxes = c.N_C * c.rows * c.sub_terrain_size * c.sub_terrain_size * c.D_max / (c.s_min * c.s_min);
  if (most_boxes > kMaxTerrainBoxes)
    m.fail("s_min",
           fmt::format("lets the curriculum hold up to {:.3g} boxes (D_max {} of {} x {} sub-terrains of {} m), "
                       "more than the {:.3g} allowed; raise s_min or shrink the curriculum",
                       most_boxes, c.D_max, c.N_C, c.rows, c.sub_terrain_size, kMaxTerrainBoxes));
  c.passages = read_passages(m.map("passages"), c.N_C);
  if (c.passages.centre_jitter + 0.5 * c.passages.gap_max + c.passages.wall_length[1] > c.sub_terrain_size)
    m.map("passages").fail("wall_length", fmt::format("gate does not fit a {} m sub-terrain", c.sub_terrain_size));
  m.finish();
  return c;
}

}  // namespace tandem
