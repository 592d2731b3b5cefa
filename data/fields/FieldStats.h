// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a field holds, summarised: the range and mean of its finite values
// (NaN and inf are counted apart, never folded into a range), for one
// component or for the magnitude of its tuples.
#include "fields/ColorScale.h"
#include "fields/FieldArray.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace qv {

// Which number of a tuple a colouring or a range reads: a component, or the
// magnitude (kMagnitude). A one-component array's magnitude is its value,
// sign kept, so scalars read the same either way.
inline constexpr int kMagnitude = -1;
double fieldValue(const FieldArray& f, std::size_t tuple, int component);
// How a component is named to a user, as ParaView does: "Magnitude", "X",
// "Y", "Z" for up to three components, else its number.
std::string componentName(int components, int component);

struct FieldRange {
  double min = 0.0, max = 0.0, mean = 0.0;
  std::size_t finite = 0;    // values the range is made of
  std::size_t nonFinite = 0; // NaN or infinite values
  bool valid() const { return finite > 0; }
};

FieldRange fieldRange(const FieldArray& f, int component = kMagnitude);

// One line of --info's "arrays" list.
struct FieldSummary {
  std::string name;
  FieldAssociation association = FieldAssociation::Point;
  int components = 1;
  FieldRange range;      // of the magnitude for vectors
  bool computed = false; // made by quatview (--color-by mean-curvature), not read
  // The colour scale of the colouring that names it (--info --color-by).
  std::optional<ColorScale> scale;
};

std::vector<FieldSummary> summarizeFields(const FieldList& fields);

// "array 'q' has 3 NaN or infinite values; ..." for each array that has any.
std::vector<std::string> nonFiniteWarnings(const FieldList& fields);

} // namespace qv
