// SPDX-License-Identifier: BSD-3-Clause
#include "math/QuatInterp.h"

#include "math/Quaternion.h"

#include <cmath>

namespace qv {

double quatDot(const Quat& a, const Quat& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

Vec3 quatLog(const Quat& q) {
  const Vec3 v = quatVector(q);
  const double s = glm::length(v);
  if (!(s > 0.0)) {
    return Vec3(0.0);
  }
  // atan2 keeps the angle accurate near 0 and pi; atan2(s, w) / s has no
  // cancellation, so tiny angles lose nothing.
  return v * (std::atan2(s, q.w) / s);
}

Quat quatExp(const Vec3& v) {
  const double a = glm::length(v);
  if (!(a > 0.0)) {
    return quatIdentity();
  }
  return quatFromVector(v * (std::sin(a) / a), std::cos(a));
}

Quat slerp(const Quat& q0, const Quat& q1, double u) {
  // q0 (q0^-1 q1)^u [5]; equal to the sin((1-u)theta)/sin(theta) form.
  const Vec3 w = quatLog(quatMul(quatConjugate(q0), q1));
  return renormalize(quatMul(q0, quatExp(u * w)));
}

Quat slerpShortest(const Quat& q0, const Quat& q1, double u) {
  const Quat target = quatDot(q0, q1) < 0.0 ? Quat(-q1.w, -q1.x, -q1.y, -q1.z) : q1;
  return slerp(q0, target, u);
}

Quat squad(const Quat& q0, const Quat& a, const Quat& b, const Quat& q1, double u) {
  return slerp(slerp(q0, q1, u), slerp(a, b, u), 2.0 * u * (1.0 - u));
}

Vec3 relativeLog(const Quat& q, const Quat& r) {
  return quatLog(canonical(quatMul(quatConjugate(q), r)));
}

Quat squadControl(const Quat& prev, const Quat& q, const Quat& next) {
  return renormalize(quatMul(q, quatExp(-(relativeLog(q, next) + relativeLog(q, prev)) / 4.0)));
}

Vec3 keyTangent(const Quat& q, const std::optional<Quat>& prev, double hPrev,
                const std::optional<Quat>& next, double hNext) {
  const bool hasPrev = prev.has_value() && hPrev > 0.0;
  const bool hasNext = next.has_value() && hNext > 0.0;
  if (hasPrev && hasNext) {
    // log(q^-1 prev) points back along the curve, hence the minus.
    return (relativeLog(q, *next) - relativeLog(q, *prev)) / (hPrev + hNext);
  }
  if (hasNext) {
    return relativeLog(q, *next) / hNext;
  }
  if (hasPrev) {
    return -relativeLog(q, *prev) / hPrev;
  }
  return Vec3(0.0);
}

// Why these controls: squad's derivative at u = 0 is q0 (w + 2 log(q0^-1 a)),
// with w = log(q0^-1 q1), and at u = 1 it is q1 (w' - 2 log(q1^-1 b)), with
// w' = -log(q1^-1 q0). Setting them to h v0 and h v1 (u runs h times faster
// than t) and solving for a and b gives the two formulas below.
Quat squadOutgoingControl(const Quat& q0, const Quat& q1, const Vec3& v0, double h) {
  const Vec3 w = relativeLog(q0, q1);
  return renormalize(quatMul(q0, quatExp((h * v0 - w) / 2.0)));
}

Quat squadIncomingControl(const Quat& q0, const Quat& q1, const Vec3& v1, double h) {
  const Vec3 wBack = relativeLog(q1, q0);
  return renormalize(quatMul(q1, quatExp(-(h * v1 + wBack) / 2.0)));
}

} // namespace qv
