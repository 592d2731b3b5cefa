// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// "Show only" by an array's values (issue 30), as ParaView's Threshold: an
// object draws only the cells whose value lies in [min, max] (a material of
// a multi-material mesh, a range of a result). A plain value per object,
// saved in sessions and read from --threshold NAME,MIN,MAX; the numbers are
// fieldValue()'s (a vector's magnitude).
#include "fields/FieldArray.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace qv {

struct Threshold {
  std::string array; // empty: every cell is drawn
  double min = 0.0;
  double max = 0.0;
  bool active() const { return !array.empty(); }
  bool operator==(const Threshold& o) const {
    return array == o.array && min == o.min && max == o.max;
  }
  bool operator!=(const Threshold& o) const { return !(*this == o); }
};

// What is wrong with a threshold's range, "" when nothing: not two finite
// numbers, or min above max.
std::string thresholdProblem(const Threshold& t);

// The faces a threshold keeps, in order: a face array's value in range, or
// for a point array every corner's (ParaView's "All Scalars"). Faces are
// `corners` back to back, face f at [offsets[f], offsets[f + 1]) (offsets
// null: triangles). Corners beyond the array's tuples fail the test.
std::vector<std::uint32_t> keptFaces(const FieldArray& field, const Threshold& t,
                                     const std::uint32_t* corners, const std::size_t* offsets,
                                     std::size_t faces);

} // namespace qv
