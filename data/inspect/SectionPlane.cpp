// SPDX-License-Identifier: BSD-3-Clause
#include "inspect/SectionPlane.h"

#include "math/QuatInterp.h"
#include "math/Quaternion.h"
#include "math/Transforms.h"

#include <cmath>
#include <stdexcept>

namespace qv {
namespace {
bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
} // namespace

std::string sectionPlaneProblem(const Vec3& origin, const Vec3& normal) {
  if (!finite(origin)) {
    return "the origin is not a finite point";
  }
  if (!finite(normal)) {
    return "the normal is not a finite vector";
  }
  const double length = glm::length(normal);
  // A normal this short has no direction worth trusting (and 1/length overflows).
  if (!(length > 1e-12) || !std::isfinite(1.0 / length)) {
    return "the normal is zero";
  }
  return "";
}

SectionPlane makeSectionPlane(const Vec3& origin, const Vec3& normal) {
  if (const std::string problem = sectionPlaneProblem(origin, normal); !problem.empty()) {
    throw std::invalid_argument(problem);
  }
  return {true, origin, glm::normalize(normal)};
}

SectionPlane planeFacingView(const Vec3& center, const Vec3& viewDirection) {
  return makeSectionPlane(center, viewDirection);
}

SectionPlane flipped(const SectionPlane& p) {
  return {p.enabled, p.origin, -p.normal};
}

double signedDistance(const SectionPlane& p, const Vec3& x) {
  return glm::dot(p.normal, x - p.origin);
}

Mat4 planeFrame(const SectionPlane& p, const Quat& spin) {
  return affine(quatToMatrix(spin), p.origin); // (9.3)
}

Mat4 planeFrame(const SectionPlane& p) {
  return planeFrame(p, rotationBetween(Vec3(0.0, 0.0, 1.0), p.normal));
}

SectionPlane planeFromFrame(const Mat4& frame, bool enabled) {
  const Vec3 n = linearPart(frame) * Vec3(0.0, 0.0, 1.0);
  SectionPlane p = makeSectionPlane(translationPart(frame), n);
  p.enabled = enabled;
  return p;
}

SectionPlane planeInObjectSpace(const SectionPlane& p, const Mat4& matrix) {
  const Mat3 a = linearPart(matrix);
  SectionPlane local = makeSectionPlane(transformPoint(inverseAffine(matrix), p.origin),
                                        glm::transpose(a) * p.normal);
  local.enabled = p.enabled;
  return local;
}

SectionPlane interpolatePlane(const SectionPlane& a, const SectionPlane& b, double u) {
  if (u >= 1.0) {
    return b;
  }
  if (u <= 0.0) {
    return a;
  }
  const Quat turn = slerp(quatIdentity(), rotationBetween(a.normal, b.normal), u);
  SectionPlane out;
  out.enabled = a.enabled;
  out.origin = a.origin + u * (b.origin - a.origin);
  out.normal = glm::normalize(rotate(turn, a.normal));
  return out;
}

} // namespace qv
