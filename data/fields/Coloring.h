// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// How one object is coloured by a field: a plain value, saved per object in
// sessions and read from --color-by, --component, --colormap, --range, --log
// and --scalar-bar. The numbers it maps are those of fieldValue().
#include "fields/ColorScale.h"
#include "fields/FieldStats.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace qv {

// How an automatic range is taken from the values (issue 27): their whole
// finite range, the 1st to 99th percentile (a few outlier vertices, as a
// curvature has, would otherwise leave the surface one colour), or the
// percentiles only where the tails are extreme (the default).
enum class AutoRange { Smart, Full, Percentile };
const char* autoRangeName(AutoRange mode); // "auto", "full", "percentile"
std::optional<AutoRange> autoRangeFromName(const std::string& name);

struct Coloring {
  std::string array;          // a file array or a computed field; empty: the solid colour
  int component = kMagnitude; // which number of a tuple (vectors), kMagnitude for the length
  std::string colormap = "viridis";
  std::optional<std::array<double, 2>> range; // fixed; unset: automatic, as autoRange says
  AutoRange autoRange = AutoRange::Smart;
  bool log = false;
  bool scalarBar = false;
  bool active() const { return !array.empty(); }
  bool operator==(const Coloring& o) const {
    return array == o.array && component == o.component && colormap == o.colormap &&
           range == o.range && autoRange == o.autoRange && log == o.log && scalarBar == o.scalarBar;
  }
  bool operator!=(const Coloring& o) const { return !(*this == o); }
};

// What is wrong with a colouring's settings, "" when nothing: an unknown
// colormap, a range that is not two finite increasing numbers, a log scale
// over a range that reaches zero.
std::string coloringProblem(const Coloring& coloring);

// The scale a colouring maps its field's values over (fields/ColorScale.h):
// the fixed range, else taken from the finite values (for a log scale, the
// positive ones) as autoRange says. A field of one value is widened so its
// colour is the map's middle, not an end.
ColorScale colorScale(const Coloring& coloring, const FieldArray& field);

// The colour bar's title, in the view and in ParaView alike: the array, the
// component of a vector as the Colour dock names it ("displacement Z",
// "velocity Magnitude"), and "(log)" on a log scale.
std::string colorBarTitle(const Coloring& coloring, int components);

// How many of the values the scale maps lie beyond its ends (they take the
// end colours).
std::size_t valuesBeyond(const FieldArray& field, int component, const ColorScale& scale);

// A value's position on the map, in [0, 1] (values outside the range take
// the end colours); NaN for a value with no place (NaN, inf, <= 0 on a log
// scale), which is drawn in kNanColor.
double scalePosition(const ColorScale& scale, double value);

} // namespace qv
