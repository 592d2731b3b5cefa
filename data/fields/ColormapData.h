// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The colormaps' control points as published (scripts/gen-colormaps.py
// writes ColormapData.cpp from matplotlib's data).
#include <cstddef>
#include <vector>

namespace qv {

struct ColormapPoint {
  double x, r, g, b; // position in [0,1], colour in [0,1]
};

struct ColormapTable {
  const char* name;
  const ColormapPoint* points;
  std::size_t count;
};

// viridis, inferno, cividis, coolwarm, grey.
const std::vector<ColormapTable>& colormapTables();

} // namespace qv
