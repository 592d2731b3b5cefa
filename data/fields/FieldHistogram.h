// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// How a field's values spread over its colour scale: equal bins across the
// scale (equal in log10 on a log scale), so each bin is one stretch of the
// colormap. Values outside the scale count in the end bins (they are drawn
// in the end colours); NaN, inf and, on a log scale, values <= 0 are left out.
#include "fields/Coloring.h"

#include <cstddef>
#include <vector>

namespace qv {

std::vector<std::size_t> fieldHistogram(const FieldArray& field, int component,
                                        const ColorScale& scale, int bins);

} // namespace qv
