#include "fields/Coloring.h"

#include "fields/Colormap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace qv {

std::string coloringProblem(const Coloring& c) {
  if (findColormap(c.colormap) == nullptr) {
    std::string names;
    for (const std::string& n : colormapNames()) {
      names += (names.empty() ? "" : ", ") + n;
    }
    return "unknown colormap '" + c.colormap + "' (there are " + names + ")";
  }
  if (c.range) {
    const double lo = (*c.range)[0], hi = (*c.range)[1];
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
      return "the range must be two finite numbers, the first smaller";
    }
    if (c.log && lo <= 0.0) {
      return "a log scale needs a range above zero";
    }
  }
  if (c.component < kMagnitude) {
    return "the component must be 0 or more, or the magnitude";
  }
  return {};
}

ColorScale colorScale(const Coloring& c, const FieldArray& field) {
  ColorScale s;
  s.log = c.log;
  if (c.range) {
    s.min = (*c.range)[0];
    s.max = (*c.range)[1];
    s.valid = true;
    return s;
  }
  const std::size_t n = field.tuples();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = fieldValue(field, i, c.component);
    if (!std::isfinite(v) || (c.log && v <= 0.0)) {
      continue;
    }
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(lo <= hi)) {
    return s; // nothing to map: every value takes the NaN colour
  }
  if (lo == hi) {
    // One value: put it in the middle of the map (ParaView widens the same way).
    const double pad = c.log ? 0.0 : (lo == 0.0 ? 1.0 : std::fabs(lo) * 0.5);
    s.min = c.log ? lo / 2.0 : lo - pad;
    s.max = c.log ? lo * 2.0 : hi + pad;
  } else {
    s.min = lo;
    s.max = hi;
  }
  s.valid = true;
  return s;
}

double scalePosition(const ColorScale& s, double v) {
  if (!s.valid || !std::isfinite(v) || (s.log && v <= 0.0)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  double t = s.log ? (std::log10(v) - std::log10(s.min)) / (std::log10(s.max) - std::log10(s.min))
                   : (v - s.min) / (s.max - s.min);
  return std::clamp(t, 0.0, 1.0);
}

} // namespace qv
