// SPDX-License-Identifier: BSD-3-Clause
#include "fields/Colormap.h"

#include <algorithm>
#include <cmath>

namespace qv {

std::vector<std::string> colormapNames() {
  std::vector<std::string> names;
  for (const ColormapTable& t : colormapTables()) {
    names.emplace_back(t.name);
  }
  return names;
}

const ColormapTable* findColormap(std::string_view name) {
  if (name == "gray") {
    name = "grey";
  } else if (name == "blue-white-red") {
    name = "coolwarm";
  }
  for (const ColormapTable& t : colormapTables()) {
    if (name == t.name) {
      return &t;
    }
  }
  return nullptr;
}

Rgb colormapColor(const ColormapTable& map, double t) {
  t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
  const ColormapPoint* end = map.points + map.count;
  // The first point at or after t; the table's x run from 0 to 1.
  const ColormapPoint* hi = std::lower_bound(
      map.points, end, t, [](const ColormapPoint& p, double x) { return p.x < x; });
  if (hi == map.points) {
    return {hi->r, hi->g, hi->b};
  }
  if (hi == end) {
    --hi;
    return {hi->r, hi->g, hi->b};
  }
  const ColormapPoint* lo = hi - 1;
  const double w = (t - lo->x) / (hi->x - lo->x);
  return {lo->r + w * (hi->r - lo->r), lo->g + w * (hi->g - lo->g), lo->b + w * (hi->b - lo->b)};
}

} // namespace qv
