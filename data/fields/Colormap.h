// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Colormaps by name and the colour at a position: linear interpolation in
// RGB between the published control points (ColormapData), as ParaView's
// RGB colour space does, so both draw a value in the same colour.
#include "fields/ColormapData.h"

#include <string>
#include <string_view>
#include <vector>

namespace qv {

struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;
};

// Values that are NaN or infinite: magenta, which none of the maps contains.
inline constexpr Rgb kNanColor{1.0, 0.0, 1.0};
inline constexpr const char* kDefaultColormap = "viridis";

std::vector<std::string> colormapNames(); // viridis, inferno, cividis, coolwarm, grey
// Null for an unknown name; "gray" and "blue-white-red" are accepted too.
const ColormapTable* findColormap(std::string_view name);
// t is clamped to [0, 1].
Rgb colormapColor(const ColormapTable& map, double t);

} // namespace qv
