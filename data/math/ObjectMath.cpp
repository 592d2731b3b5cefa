// SPDX-License-Identifier: BSD-3-Clause
#include "math/ObjectMath.h"

#include "math/Quaternion.h"
#include "math/Transforms.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace qv {

Mat4 objectViewTransform(const Quat& q, const Vec3& t, const Vec3& cView) {
  const Mat4 rotation = affine(quatToMatrix(quatConjugate(q)), Vec3(0.0)); // M^(q_rot*) by (9.3)
  return translation(t) * translation(cView) * rotation * translation(-cView);
}

Mat4 objectWorldTransform(const Mat4& mView, const Mat4& xView) {
  const auto mViewInv = inverseOrthonormal(mView, 1e-9); // (9.1)
  if (!mViewInv) {
    throw std::invalid_argument("objectWorldTransform: the view matrix is not rigid");
  }
  return *mViewInv * xView * mView;
}

Mat4 manipulatedMatrix(const Mat4& x0, const Mat4& mView, const Quat& q, const Vec3& t,
                       const Vec3& cWorld) {
  const Vec3 cView = transformPoint(mView, cWorld);
  return objectWorldTransform(mView, objectViewTransform(q, t, cView)) * x0;
}

Vec3 viewPanOffset(double dx, double dy, double depth, double viewAngleDeg, int h, bool parallel,
                   double parallelScale) {
  const double halfHeight = parallel ? parallelScale : depth * std::tan(viewAngleDeg * kPi / 360.0);
  const double k = 2.0 * halfHeight / std::max(1, h);
  return Vec3(dx * k, dy * k, 0.0);
}

Vec3 viewZoomOffset(const Vec3& cView, const Vec3& t, double factor, double minDistance) {
  if (!(factor > 0.0) || !std::isfinite(factor)) {
    return t;
  }
  const Vec3 current = cView + t;
  const double distance = glm::length(current);
  if (!(distance > 0.0)) {
    return t;
  }
  const double newDistance = std::max(distance * factor, std::min(distance, minDistance));
  return current * (newDistance / distance) - cView;
}

} // namespace qv
