// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The transform dock's parameters as a matrix (reference 9.1 scaling and
// shearing), about a centre so the object stays where it is.
#include "math/MathTypes.h"
#include "math/Transforms.h"

#include <array>

namespace qv {

struct ShearScale {
  Vec3 scale{1.0};
  std::array<double, 6> shear{}; // indexed like kAllShearPairs: xy, xz, yx, yz, zx, zy
  bool isIdentity() const;
};

// T(c) * S * H_xy * H_xz * H_yx * H_yz * H_zx * H_zy * T(-c): the shears in a
// fixed order (they do not commute), then the scale.
Mat4 shearScaleMatrix(const ShearScale& p, const Vec3& centre);

} // namespace qv
