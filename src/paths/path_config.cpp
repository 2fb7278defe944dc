#include "paths/path_config.h"

#include <fmt/format.h>

#include <cmath>

#include "core/yaml_reader.h"

namespace tandem {

PathConfig read_paths(const YamlMap& m) {
  PathConfig c;
  c.n_p = m.integer("n_p", Bound::closed(2, 100000));
  c.d_s_wp = m.number("d_s_wp", Bound::closed(0.0, 10.0));
  c.N_P = m.integer("N_P", Bound::closed(1, 100000));
  c.l_min = m.number("l_min", Bound::closed(0.1, 1000.0));
  c.l_max = m.number("l_max", Bound::closed(0.1, 1000.0));
  require_order(m, "l_min", c.l_min, "l_max", c.l_max);
  c.R_wp = m.number("R_wp", Bound::closed(0.01, 10.0));
  c.connect_radius = m.number("connect_radius", Bound::closed(0.1, 50.0));
  c.paths_per_source = m.integer("paths_per_source", Bound::closed(1, 1000));
  m.finish();
  return c;
}

}  // namespace tandem
