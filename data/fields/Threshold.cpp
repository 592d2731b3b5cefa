// SPDX-License-Identifier: BSD-3-Clause
#include "fields/Threshold.h"

#include "fields/FieldStats.h"

#include <cmath>

namespace qv {

std::string thresholdProblem(const Threshold& t) {
  if (!std::isfinite(t.min) || !std::isfinite(t.max)) {
    return "the range must be two finite numbers";
  }
  if (t.min > t.max) {
    return "the range's minimum is above its maximum";
  }
  return {};
}

std::vector<std::uint32_t> keptFaces(const FieldArray& field, const Threshold& t,
                                     const std::uint32_t* corners, const std::size_t* offsets,
                                     std::size_t faces) {
  auto inRange = [&](std::size_t tuple) {
    if (tuple >= field.tuples()) {
      return false;
    }
    const double v = fieldValue(field, tuple, kMagnitude);
    return v >= t.min && v <= t.max; // NaN is in no range
  };
  std::vector<std::uint32_t> kept;
  for (std::size_t f = 0; f < faces; ++f) {
    bool keep = true;
    if (field.association == FieldAssociation::Cell) {
      keep = inRange(f);
    } else {
      const std::size_t b = offsets ? offsets[f] : 3 * f, e = offsets ? offsets[f + 1] : 3 * f + 3;
      for (std::size_t c = b; c < e && keep; ++c) {
        keep = inRange(corners[c]);
      }
    }
    if (keep) {
      kept.push_back(static_cast<std::uint32_t>(f));
    }
  }
  return kept;
}

} // namespace qv
