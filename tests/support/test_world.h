#pragma once
// Shared by the tests that build worlds straight from a config.
#include "config/config.h"
#include "sim/world.h"

namespace tandem::testing {

/// The world spec of a whole config's sections (the env's is EpisodeSource::world_spec).
inline WorldSpec world_spec(const Config& c, double bar_length = 0.0) {
  return WorldSpec::from_sections(c.system, c.sim, c.locomotion, c.quadruped, bar_length);
}

}  // namespace tandem::testing
