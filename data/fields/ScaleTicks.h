// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Where a colour scale is labelled (the colour bar of a view, the Colour
// dock's histogram): "nice" values at 1, 2 or 5 times a power of ten on a
// linear scale; decades on a log scale (with 2 and 5 between them when the
// scale spans few decades), each at its place on the scale. Labels are short
// and never end in a bare point ("200", not "200.").
#include "fields/ColorScale.h"

#include <string>
#include <vector>

namespace qv {

struct ScaleTick {
  double value = 0.0;
  double position = 0.0; // on the scale, 0 at its minimum, 1 at its maximum
  std::string label;
};

// At most about maxTicks ticks inside [scale.min, scale.max], in increasing
// order. An invalid scale has none.
std::vector<ScaleTick> scaleTicks(const ColorScale& scale, int maxTicks);

// A value as a tick label, to the precision a tick spacing of `step` needs
// (0: three significant digits): "0", "-100", "0.25", "1e-05", "2.5e+06".
std::string tickLabel(double value, double step = 0.0);

// The ends of a scale as labels, to 3 significant digits ("0.00176", "5").
std::string endLabel(double value);

} // namespace qv
