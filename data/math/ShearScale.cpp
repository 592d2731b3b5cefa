// SPDX-License-Identifier: BSD-3-Clause
#include "math/ShearScale.h"

namespace qv {

bool ShearScale::isIdentity() const {
  for (double s : shear) {
    if (s != 0.0) {
      return false;
    }
  }
  return scale == Vec3(1.0);
}

Mat4 shearScaleMatrix(const ShearScale& p, const Vec3& centre) {
  Mat4 h(1.0);
  for (std::size_t i = 0; i < kAllShearPairs.size(); ++i) {
    h = h * shearing(kAllShearPairs[i], p.shear[i]);
  }
  return translation(centre) * scaling(p.scale) * h * translation(-centre);
}

} // namespace qv
