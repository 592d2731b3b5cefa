// SPDX-License-Identifier: BSD-3-Clause
#include "fields/FieldHistogram.h"

#include <algorithm>
#include <cmath>

namespace qv {

std::vector<std::size_t> fieldHistogram(const FieldArray& field, int component,
                                        const ColorScale& scale, int bins) {
  std::vector<std::size_t> counts(static_cast<std::size_t>(std::max(bins, 1)), 0);
  if (!scale.valid) {
    return counts;
  }
  const double last = static_cast<double>(counts.size() - 1);
  for (std::size_t i = 0; i < field.tuples(); ++i) {
    const double t = scalePosition(scale, fieldValue(field, i, component));
    if (std::isnan(t)) {
      continue;
    }
    // t is in [0, 1]; t = 1 belongs to the last bin.
    const auto bin = static_cast<std::size_t>(std::min(last, std::floor(t * (last + 1.0))));
    ++counts[bin];
  }
  return counts;
}

} // namespace qv
