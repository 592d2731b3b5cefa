// SPDX-License-Identifier: BSD-3-Clause
#include "math/Quaternion.h"

#include <algorithm>
#include <cmath>

namespace qv {

Quat quatIdentity() {
  return Quat(1.0, 0.0, 0.0, 0.0);
} // GLM's constructor is (w, x, y, z)

Vec3 quatVector(const Quat& q) {
  return Vec3(q.x, q.y, q.z);
}

Quat quatFromVector(const Vec3& v, double w) {
  return Quat(w, v.x, v.y, v.z);
}

Quat quatMul(const Quat& q, const Quat& r) {
  const Vec3 qv = quatVector(q), rv = quatVector(r);
  // (q_v x r_v + r_w q_v + q_w r_v, q_w r_w - q_v . r_v)
  const Vec3 v = glm::cross(qv, rv) + r.w * qv + q.w * rv;
  return quatFromVector(v, q.w * r.w - glm::dot(qv, rv));
}

Quat quatAdd(const Quat& q, const Quat& r) {
  return Quat(q.w + r.w, q.x + r.x, q.y + r.y, q.z + r.z);
}

Quat quatConjugate(const Quat& q) {
  return Quat(q.w, -q.x, -q.y, -q.z);
}

double quatNorm(const Quat& q) {
  return q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
}

Quat quatFromAxisAngle(const Vec3& axis, double angle) {
  const double len = glm::length(axis);
  if (!(len > 0.0)) {
    return quatIdentity();
  }
  return quatFromVector(std::sin(angle / 2.0) * axis / len, std::cos(angle / 2.0));
}

double quatAngle(const Quat& q) {
  const Quat c = canonical(renormalize(q));
  // atan2 stays accurate near 0 and pi where acos(w) does not.
  return 2.0 * std::atan2(glm::length(quatVector(c)), c.w);
}

Vec3 rotate(const Quat& q, const Vec3& p) {
  // (9.2) with n(q) = 1, so q^-1 = q*.
  return quatVector(quatMul(quatMul(q, quatFromVector(p)), quatConjugate(q)));
}

Mat3 quatToMatrix(const Quat& q) {
  const double x = q.x, y = q.y, z = q.z, w = q.w;
  Mat3 m;
  // (9.3), written row by row; GLM indexes m[column][row].
  m[0][0] = 1.0 - 2.0 * (y * y + z * z);
  m[1][0] = 2.0 * (x * y - w * z);
  m[2][0] = 2.0 * (x * z + w * y);
  m[0][1] = 2.0 * (x * y + w * z);
  m[1][1] = 1.0 - 2.0 * (x * x + z * z);
  m[2][1] = 2.0 * (y * z - w * x);
  m[0][2] = 2.0 * (x * z - w * y);
  m[1][2] = 2.0 * (y * z + w * x);
  m[2][2] = 1.0 - 2.0 * (x * x + y * y);
  return m;
}

Quat rotationBetween(const Vec3& sRaw, const Vec3& tRaw) {
  // Scaled by the largest component first, so huge inputs do not overflow
  // the length (only the directions matter).
  auto prescale = [](const Vec3& v) {
    const double big = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    return (big > 0.0 && std::isfinite(big)) ? v / big : v;
  };
  const Vec3 sIn = prescale(sRaw), tIn = prescale(tRaw);
  const double ls = glm::length(sIn), lt = glm::length(tIn);
  if (!(ls > 0.0) || !(lt > 0.0) || !std::isfinite(ls) || !std::isfinite(lt)) {
    return quatIdentity();
  }
  const Vec3 s = sIn / ls, t = tIn / lt;
  // (9.4) divides by sqrt(2(1 + s.t)). For unit s, t that is exactly |s + t|,
  // which we compute from s + t directly: 1 + s.t cancels catastrophically
  // when s is close to -t, while s + t keeps its relative precision.
  const double sum = glm::length(s + t);
  // Below this the cross product is mostly rounding noise (its error, ~1e-16,
  // over its size, ~sum), so its axis would be worse than any perpendicular one.
  constexpr double kAntipodal = 1e-8;
  if (sum < kAntipodal) {
    // s = -t: every axis perpendicular to s gives a half turn onto t. The
    // reference is silent here; we take the one from the coordinate axis least
    // aligned with s, so the choice is deterministic and well conditioned.
    const Vec3 a = glm::abs(s);
    const Vec3 e =
        (a.x <= a.y && a.x <= a.z) ? Vec3(1, 0, 0) : (a.y <= a.z ? Vec3(0, 1, 0) : Vec3(0, 0, 1));
    const Vec3 u = glm::normalize(glm::cross(s, e));
    return quatFromVector(u, 0.0);
  }
  const Quat q = quatFromVector(glm::cross(s, t) / sum, sum / 2.0);
  return renormalize(q); // absorbs rounding; a no-op in exact arithmetic
}

Quat renormalize(const Quat& q) {
  const double n = quatNorm(q);
  if (!(n > 0.0) || !std::isfinite(n)) {
    return quatIdentity();
  }
  const double inv = 1.0 / std::sqrt(n);
  return Quat(q.w * inv, q.x * inv, q.y * inv, q.z * inv);
}

Quat canonical(const Quat& q) {
  return q.w < 0.0 ? Quat(-q.w, -q.x, -q.y, -q.z) : q;
}

double rotationDistance(const Quat& a, const Quat& b) {
  return quatAngle(quatMul(quatConjugate(a), b));
}

} // namespace qv
