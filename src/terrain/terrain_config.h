#pragma once
// Terrain section of the config (paper III-B): the curriculum of box clutter and our passage gates.
// Each key is declared once, below (core/config_fields.h); configs/paper.yaml holds every value.
#include <vector>

#include "core/config_fields.h"

namespace tandem {

class YamlMap;

/// The most curriculum levels (terrain.N_C); a first level of a feature at or past N_C switches it off.
inline constexpr int kMaxLevels = 200;

/// The largest curriculum height grid accepted (about 0.5 GB for the heights and the distance field).
inline constexpr double kMaxTerrainCells = 3.0e7;
/// The most boxes the curriculum may ask for (D_max of every sub-terrain covered with the smallest boxes).
inline constexpr double kMaxTerrainBoxes = 1.0e5;

/// Passage sub-terrains (ours): from `first_level` on, each sub-terrain holds a gate of two facing boxes on a
/// line of random orientation, its gap narrowing linearly from gap_max to gap_min over the levels, and
/// `lanes_per_gate` paths through it (start `approach` before the gap, end `exit` past it, sometimes a turn
/// after) or, with `elbow_prob`, an L corridor of four walls whose lanes round its bend; the paper's random boxes fill the rest to the level's occupancy, kept `lane_clearance` off the lanes. With `narrow_prob` a gate
/// takes a gap from `narrow_gap` whatever its level: the pair must pass it in single file. With `bay_prob` a
/// sub-terrain holds a bay instead: a goal between three walls that fits the pair abreast and not in single file.
// clang-format off
/// The keys of `terrain.passages`, one line each (core/config_fields.h); read with the curriculum's N_C in scope.
#define TANDEM_PASSAGE_KEYS(X) \
  X(integer, first_level, Bound::closed(0, N_C - 1), "levels below are the paper's terrain alone (learn to track in free space first)") \
  X(number, gap_max, Bound::closed(0.5, 20.0), "gap between the gate's two facing boxes at first_level [m]") \
  X(number, gap_min, Bound::closed(0.5, 20.0), "... at the last level, linear in between [m]") \
  X(range, wall_length, Bound::closed(0.1, 20.0), "side of a gate box along the gate line [m]") \
  X(range, approach, Bound::closed(0.1, 20.0), "start distance before the gap [m]") \
  X(range, exit, Bound::closed(0.1, 20.0), "end distance past the gap, and the turn's leg [m]") \
  X(number, approach_angle_deg, Bound::closed(0.0, 80.0), "lane direction drawn within +-this of the gate normal [deg]") \
  X(number, lateral_offset, Bound::closed(0.0, 5.0), "start offset across the lane, +-[m]") \
  X(number, centre_jitter, Bound::closed(0.0, 10.0), "gate centre within +-this of the sub-terrain centre [m]") \
  X(number, gate_waypoint_prob, Bound::closed(0.0, 1.0), "chance the gap centre is a waypoint of the lane") \
  X(number, turn_prob, Bound::closed(0.0, 1.0), "chance a lane turns after the gap") \
  X(range, turn_deg, Bound::closed(0.0, 180.0), "turn angle range (either side) [deg]") \
  X(number, lane_clearance, Bound::closed(0.0, 10.0), "random boxes stay this far from every lane [m]") \
  X(integer, lanes_per_gate, Bound::closed(0, 100), "paths through each gate (both directions), beside the paper's Dijkstra paths") \
  X(number, chain_prob, Bound::closed(0.0, 1.0), "chance a gate from chain_first_level on has a second gate behind it") \
  X(integer, chain_first_level, Bound::closed(0, kMaxLevels), "first level of chains (at or past N_C: none)") \
  X(range, chain_spacing, Bound::closed(1.0, 20.0), "distance between the two gate lines [m]") \
  X(range, chain_offset, Bound::closed(0.0, 10.0), "the second opening's shift along the gate line, either side [m]") \
  X(number, chain_turn_deg, Bound::closed(0.0, 80.0), "the second gate line turned within +-this of the first [deg]") \
  X(number, elbow_prob, Bound::closed(0.0, 1.0), "chance a sub-terrain from elbow_first_level on holds an L corridor instead of a gate") \
  X(integer, elbow_first_level, Bound::closed(0, kMaxLevels), "first level of elbows (at or past N_C: none)") \
  X(range, elbow_width, Bound::closed(0.5, 20.0), "corridor width between its walls [m]") \
  X(range, elbow_leg, Bound::closed(0.5, 20.0), "length of each leg's centre line up to the bend point [m]") \
  X(number, elbow_start_min, Bound::closed(0.0, 20.0), "a lane starts (and ends) at least this far into a leg from the bend [m]") \
  X(number, elbow_lateral_offset, Bound::closed(0.0, 5.0), "a lane's start off the leg's centre line, +-[m]") \
  X(number, narrow_prob, Bound::closed(0.0, 1.0), "chance a gate from narrow_first_level on takes a gap drawn from narrow_gap, not its level's") \
  X(integer, narrow_first_level, Bound::closed(0, kMaxLevels), "first level of narrow gates (at or past N_C: none)") \
  X(range, narrow_gap, Bound::closed(0.5, 20.0), "gap of a narrow gate, narrower than the pair abreast: single file [m]") \
  X(number, narrow_approach_angle_deg, Bound::closed(0.0, 80.0), "a narrow gate's lanes come within +-this of its normal [deg]") \
  X(number, bay_prob, Bound::closed(0.0, 1.0), "chance a sub-terrain from bay_first_level on holds a bay in place of its gate: three walls round a goal the pair reaches abreast only") \
  X(integer, bay_first_level, Bound::closed(0, kMaxLevels), "first level of bays (at or past N_C: none)") \
  X(range, bay_width, Bound::closed(0.5, 20.0), "a bay's width between its side walls [m]") \
  X(range, bay_depth, Bound::closed(0.5, 20.0), "its depth from the mouth to the back wall's face [m]") \
  X(range, bay_goal_depth, Bound::closed(0.1, 20.0), "its lanes' goal this far out from the back wall, on its centre line [m]") \
  X(range, bay_approach, Bound::closed(0.1, 30.0), "a bay lane starts this far out from the mouth, within approach_angle_deg of the bay's axis [m]")
// clang-format on

struct PassageConfig {
  TANDEM_PASSAGE_KEYS(TANDEM_CONFIG_MEMBER)
};

// clang-format off
/// The keys of `terrain.relief`: patches of traversable relief in the curriculum (ours; terrain/relief.h).
#define TANDEM_TERRAIN_RELIEF_KEYS(X) \
  X(number, prob, Bound::closed(0.0, 1.0), "chance a sub-terrain from first_level on holds a relief patch (0: none, the paper's terrain)") \
  X(integer, first_level, Bound::closed(0, kMaxLevels), "first level of relief patches") \
  X(number, max_step, Bound::left_open(0.0, 5.0), "a relief edge higher than this between neighbouring cells is a cliff, an obstacle of the distance field (curriculum and scenarios) [m]") \
  X(number, mound_prob, Bound::closed(0.0, 1.0), "chance a patch is a mound of stairs on all four sides (else a ridge)") \
  X(number, flight_prob, Bound::closed(0.0, 1.0), "chance a ridge is a stair ridge (the mound's rise, run and steps) rather than a ramp ridge") \
  X(number, replace_gate_prob, Bound::closed(0.0, 1.0), "chance a sub-terrain from first_level on holds a relief patch in place of its gate (where the layout has gates); a ridge there has lanes along it over its platform (passages.lanes_per_gate, both ways)") \
  X(flag, level_scaled, "the upper ends of rise, steps, slope_deg and top grow from their lower ends at first_level to theirs at the last level (legged_gym's terrain difficulty); else drawn whole at every level") \
  X(range, rise, Bound::closed(0.01, 0.5), "a mound's or stair ridge's step height [m]") \
  X(range, run, Bound::closed(0.1, 2.0), "a mound's or stair ridge's tread depth [m]") \
  X(range, steps, Bound::closed(1.0, 20.0), "a mound's steps per side, a stair ridge's risers each way (drawn, rounded)") \
  X(range, slope_deg, Bound::closed(1.0, 45.0), "a ramp ridge's ramps [deg]") \
  X(range, top, Bound::closed(0.05, 3.0), "a ramp ridge's platform height [m]") \
  X(range, width, Bound::closed(0.5, 50.0), "a ridge's width across [m]") \
  X(range, platform, Bound::closed(0.2, 50.0), "the side of a mound's top and the length of a ridge's platform [m]")
// clang-format on

/// Relief patches of the curriculum terrain: stair mounds and ramp ridges the high level walks over (ours).
struct TerrainReliefConfig {
  TANDEM_TERRAIN_RELIEF_KEYS(TANDEM_CONFIG_MEMBER)
};

/// Which terrain the curriculum trains on: the paper's random boxes, or those plus passages (PassageConfig).
enum class TerrainLayout { kRandomBoxes, kPassages };
inline constexpr ChoiceNames<TerrainLayout, 2> kTerrainLayoutNames = {
    {{TerrainLayout::kRandomBoxes, "random_boxes"}, {TerrainLayout::kPassages, "passages"}}};

// clang-format off
/// The keys of the `terrain` section but `passages`, one line each (core/config_fields.h).
#define TANDEM_TERRAIN_KEYS(X) \
  X(choice, layout, TerrainLayout, kTerrainLayoutNames, "random_boxes: the paper's terrain; passages: plus gates and elbows (ours)") \
  X(integer, N_C, Bound::closed(1, kMaxLevels), "number of curriculum levels (paper: N_C)") \
  X(number, D_max, Bound::closed(0.0, 0.6), "occupied area fraction at the hardest level (paper: D_max)") \
  X(number, H_obs, Bound::closed(0.05, 5.0), "box height [m] (paper: H_obs)") \
  X(number, s_min, Bound::closed(0.2, 10.0), "smallest box side [m] (paper: s_min)") \
  X(number, s_max, Bound::closed(0.2, 10.0), "largest box side [m] (paper: s_max)") \
  X(number, sub_terrain_size, Bound::closed(2.0, 100.0), "side of one square sub-terrain [m]") \
  X(integer, rows, Bound::closed(1, 50), "sub-terrains per level (independent random draws)") \
  X(number, border, Bound::closed(0.0, 50.0), "free margin around the whole terrain [m]") \
  X(number, grid_resolution, Bound::closed(0.02, 1.0), "height grid and distance field cell size [m]") \
  X(number, dense_prob, Bound::closed(0.0, 1.0), "chance a sub-terrain from dense_first_level on is filled to an occupancy drawn from dense_D (ours)") \
  X(integer, dense_first_level, Bound::closed(0, kMaxLevels), "first level of dense sub-terrains (at or past N_C: none)") \
  X(range, dense_D, Bound::closed(0.0, 0.6), "occupancy of a dense sub-terrain, never below its level's D_l")
// clang-format on

/// Curriculum terrain (paper III-B): N_C levels of box clutter from 0 to D_max (and, with dense_prob, some
/// sub-terrains denser than their level: ours).
struct TerrainConfig {
  TANDEM_TERRAIN_KEYS(TANDEM_CONFIG_MEMBER)
  PassageConfig passages;
  TerrainReliefConfig relief;
};

/// Reads and range-checks the `terrain` section; a bad value is a UserError naming file, line and key.
TerrainConfig read_terrain(const YamlMap& m);
/// The `terrain` keys (`passages.` before the passages'), for `tandem check --keys`.
std::vector<ConfigKeyDoc> terrain_keys();

}  // namespace tandem
