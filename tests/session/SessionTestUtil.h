// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Helpers of the session tests: cameras and sessions to test with, numerical
// derivatives of sampled curves, and comparisons that print both sides.
// Nothing here calls the interpolation under test except through the sampler
// passed in, so the derivatives are an independent check.
#include "math/CameraState.h"
#include "math/MathTypes.h"
#include "math/Quaternion.h"
#include "math/TrackballMath.h"
#include "session/Session.h"

#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <sstream>
#include <string>

namespace sessiontest {

using qv::CameraState;
using qv::Quat;
using qv::Vec3;

using qv::kPi;

inline std::string str(const Vec3& v) {
  std::ostringstream o;
  o.precision(17);
  o << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return o.str();
}
inline std::string str(const Quat& q) {
  std::ostringstream o;
  o.precision(17);
  o << "(" << q.x << ", " << q.y << ", " << q.z << "; " << q.w << ")";
  return o.str();
}

inline ::testing::AssertionResult near(const Vec3& a, const Vec3& b, double tol) {
  const double d = glm::length(a - b);
  if (d <= tol) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << str(a) << " vs " << str(b) << ": |diff| = " << d << " > " << tol;
}

// q and -q are one rotation; compare rotations, not quaternions.
inline ::testing::AssertionResult sameRotation(const Quat& a, const Quat& b, double tol) {
  const double d = qv::rotationDistance(qv::renormalize(a), qv::renormalize(b));
  if (d <= tol) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << str(a) << " vs " << str(b) << ": angle " << d << " > " << tol;
}

// Every number of two camera states within tol (rotations up to sign).
inline ::testing::AssertionResult nearCamera(const CameraState& a, const CameraState& b,
                                             double tol) {
  if (auto r = sameRotation(a.qRot, b.qRot, tol); !r) {
    return r << " (q_rot)";
  }
  if (auto r = near(a.center, b.center, tol); !r) {
    return r << " (center)";
  }
  if (auto r = near(a.t, b.t, tol); !r) {
    return r << " (t)";
  }
  if (!(std::abs(a.zEye - b.zEye) <= tol) || !(std::abs(a.viewAngle - b.viewAngle) <= tol) ||
      a.parallel != b.parallel) {
    return ::testing::AssertionFailure()
           << "z_eye " << a.zEye << " vs " << b.zEye << ", view angle " << a.viewAngle << " vs "
           << b.viewAngle << ", parallel " << a.parallel << " vs " << b.parallel;
  }
  return ::testing::AssertionSuccess();
}

inline CameraState camera(const Quat& q, const Vec3& center, double zEye, const Vec3& t,
                          double viewAngle = 30.0, bool parallel = false) {
  CameraState c;
  c.qRot = q;
  c.center = center;
  c.zEye = zEye;
  c.t = t;
  c.viewAngle = viewAngle;
  c.parallel = parallel;
  return c;
}

inline Quat axisAngle(const Vec3& axis, double angle) {
  return qv::quatFromAxisAngle(axis, angle);
}

using QuatCurve = std::function<Quat(double)>;
using PointCurve = std::function<Vec3(double)>;

// Body angular velocity 2 log(q(t0)^-1 q(t0 + s)) / s from one side only,
// second order: f'(0) ~ (4 f(s) - f(2 s)) / (2 s) with f(0) = 0 (s < 0 for the
// left side). Its truncation error is O(s^2), so s = 1e-4 resolves 1e-7.
inline Vec3 angularVelocity(const QuatCurve& q, double t0, double s) {
  const Quat q0 = qv::renormalize(q(t0));
  const auto f = [&](double ds) {
    const Quat r = qv::canonical(qv::quatMul(qv::quatConjugate(q0), qv::renormalize(q(t0 + ds))));
    const double sv = glm::length(qv::quatVector(r));
    return sv > 0.0 ? 2.0 * std::atan2(sv, r.w) / sv * qv::quatVector(r) : Vec3(0.0);
  };
  return (4.0 * f(s) - f(2.0 * s)) / (2.0 * s);
}

// The same one-sided second-order derivative of a point curve.
inline Vec3 velocity(const PointCurve& p, double t0, double s) {
  const Vec3 p0 = p(t0);
  return (4.0 * (p(t0 + s) - p0) - (p(t0 + 2.0 * s) - p0)) / (2.0 * s);
}

} // namespace sessiontest
