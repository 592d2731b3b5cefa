#pragma once
// How one object is coloured by a field: a plain value, saved per object in
// sessions and read from --color-by, --component, --colormap, --range, --log
// and --scalar-bar. The numbers it maps are those of fieldValue().
#include "fields/FieldStats.h"

#include <array>
#include <optional>
#include <string>

namespace qv {

struct Coloring {
  std::string array;          // a file array or a computed field; empty: the solid colour
  int component = kMagnitude; // which number of a tuple (vectors), kMagnitude for the length
  std::string colormap = "viridis";
  std::optional<std::array<double, 2>> range; // fixed; unset: the values' finite range
  bool log = false;
  bool scalarBar = false;
  bool active() const { return !array.empty(); }
  bool operator==(const Coloring& o) const {
    return array == o.array && component == o.component && colormap == o.colormap &&
           range == o.range && log == o.log && scalarBar == o.scalarBar;
  }
  bool operator!=(const Coloring& o) const { return !(*this == o); }
};

// What is wrong with a colouring's settings, "" when nothing: an unknown
// colormap, a range that is not two finite increasing numbers, a log scale
// over a range that reaches zero.
std::string coloringProblem(const Coloring& coloring);

// The interval values are mapped over: the fixed range, else the finite
// range of the values (for a log scale, of the positive ones). A field of one
// value is widened so its colour is the map's middle, not an end.
struct ColorScale {
  double min = 0.0, max = 1.0;
  bool log = false;
  bool valid = false; // false: no value (or, with log, no positive value) to map
};
ColorScale colorScale(const Coloring& coloring, const FieldArray& field);

// A value's position on the map, in [0, 1] (values outside the range take
// the end colours); NaN for a value with no place (NaN, inf, <= 0 on a log
// scale), which is drawn in kNanColor.
double scalePosition(const ColorScale& scale, double value);

} // namespace qv
