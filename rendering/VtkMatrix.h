// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// GLM matrices (column-major) into VTK's row-major vtkMatrix4x4 layout.
#include "math/MathTypes.h"
#include "math/Transforms.h"

#include <algorithm>

namespace qv {

inline void toVtkMatrix(const Mat4& m, double out[16]) {
  const auto rows = toRowMajor(m);
  std::copy(rows.begin(), rows.end(), out);
}

} // namespace qv
