// SPDX-License-Identifier: BSD-3-Clause
// Tests of the quaternion curves (data/math/QuatInterp.h): slerp and squad against
// VTK's independent vtkQuaternion / vtkQuaternionInterpolator, analytic
// rotations, constant speed, the antipodal cases, and the non-uniform squad
// controls.
#include "SessionTestUtil.h"
#include "math/QuatInterp.h"
#include "math/Quaternion.h"

#include <vtkNew.h>
#include <vtkQuaternion.h>
#include <vtkQuaternionInterpolator.h>

#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <vector>

using namespace qv;
using namespace sessiontest;

namespace {

// vtkQuaternion stores [w, x, y, z]; GLM's Quat constructor is (w, x, y, z) too.
vtkQuaterniond toVtk(const Quat& q) {
  return vtkQuaterniond(q.w, q.x, q.y, q.z);
}
Quat fromVtk(const double q[4]) {
  return Quat(q[0], q[1], q[2], q[3]);
}

// Keys a moderate turn apart, each on its predecessor's side (dot > 0), so
// the short-way choices of VTK and of ours agree.
std::vector<Quat> chainOfKeys(int n, unsigned seed, double maxStep) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> angle(0.2 * maxStep, maxStep), c(-1.0, 1.0);
  std::vector<Quat> keys{renormalize(Quat(0.9, 0.1, -0.3, 0.2))};
  while (static_cast<int>(keys.size()) < n) {
    const Vec3 axis(c(gen), c(gen), c(gen) + 0.1);
    keys.push_back(renormalize(quatMul(keys.back(), axisAngle(axis, angle(gen)))));
  }
  return keys;
}

} // namespace

TEST(QuatInterp, LogAndExpAreInverse) {
  for (const Quat& q : chainOfKeys(20, 7u, 2.5)) {
    const Quat c = canonical(q);
    EXPECT_TRUE(sameRotation(quatExp(quatLog(c)), c, 1e-14));
    EXPECT_NEAR(glm::length(quatLog(c)), quatAngle(c) / 2.0, 1e-14);
  }
  // Tiny angles lose nothing (no 1 - cos cancellation).
  const Quat tiny = axisAngle(Vec3(0, 0, 1), 1e-12);
  EXPECT_NEAR(quatLog(tiny).z, 0.5e-12, 1e-28);
  EXPECT_EQ(quatLog(quatIdentity()), Vec3(0.0));
}

TEST(QuatInterp, SlerpMatchesVtkSlerp) {
  const auto keys = chainOfKeys(30, 11u, 2.0);
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    for (double u : {0.0, 0.1, 0.37, 0.5, 0.81, 1.0}) {
      const vtkQuaterniond v = toVtk(keys[i]).Slerp(u, toVtk(keys[i + 1]));
      const Quat ours = slerpShortest(keys[i], keys[i + 1], u);
      // Same sign convention (both stay on q0's side): compare components.
      EXPECT_NEAR(ours.w, v.GetW(), 1e-14);
      EXPECT_NEAR(ours.x, v.GetX(), 1e-14);
      EXPECT_NEAR(ours.y, v.GetY(), 1e-14);
      EXPECT_NEAR(ours.z, v.GetZ(), 1e-14);
    }
  }
}

TEST(QuatInterp, SlerpHasConstantAngularSpeed) {
  const Quat a = renormalize(Quat(0.3, -0.5, 0.7, 0.1));
  const Quat b = quatMul(a, axisAngle(Vec3(1, 2, -1), 2.6));
  const int steps = 16;
  const double total = rotationDistance(a, b);
  for (int k = 0; k < steps; ++k) {
    const Quat q0 = slerpShortest(a, b, double(k) / steps);
    const Quat q1 = slerpShortest(a, b, double(k + 1) / steps);
    EXPECT_NEAR(rotationDistance(q0, q1), total / steps, 1e-13) << "step " << k;
  }
}

TEST(QuatInterp, SlerpMidpointIsTheHalfAngleRotation) {
  const Vec3 axis = glm::normalize(Vec3(0.2, -1.0, 0.4));
  for (double angle : {1e-9, 0.3, 1.5, 3.0, kPi}) {
    const Quat mid = slerpShortest(quatIdentity(), axisAngle(axis, angle), 0.5);
    EXPECT_TRUE(sameRotation(mid, axisAngle(axis, angle / 2.0), 1e-14)) << "angle " << angle;
    // And it turns about the same axis.
    EXPECT_TRUE(near(rotate(mid, axis), axis, 1e-14));
  }
}

TEST(QuatInterp, AntipodalQuaternionsAreTheSameRotation) {
  const Quat q = renormalize(Quat(0.4, 0.1, -0.8, 0.3));
  const Quat minusQ(-q.w, -q.x, -q.y, -q.z);
  for (double u : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const Quat r = slerpShortest(q, minusQ, u);
    EXPECT_TRUE(std::isfinite(r.w) && std::isfinite(r.x));
    EXPECT_TRUE(sameRotation(r, q, 1e-15)) << "u = " << u; // no motion at all
  }
}

TEST(QuatInterp, HalfTurnApartIsStillDefined) {
  // Rotations 180 degrees apart: q0 . q1 = 0, sin(theta) = 1, nothing divides by zero.
  const Quat a = quatIdentity();
  const Quat b = axisAngle(Vec3(0, 1, 0), kPi);
  EXPECT_NEAR(quatDot(a, b), 0.0, 1e-16);
  for (int k = 0; k <= 8; ++k) {
    const double u = k / 8.0;
    const Quat r = slerpShortest(a, b, u);
    EXPECT_TRUE(sameRotation(r, axisAngle(Vec3(0, 1, 0), u * kPi), 1e-14)) << "u = " << u;
  }
}

TEST(QuatInterp, LinearInterpolatorMatchesVtkAtNonUniformTimes) {
  const auto keys = chainOfKeys(6, 3u, 1.8);
  const std::vector<double> times{0.0, 0.3, 1.7, 2.0, 4.5, 5.0};
  vtkNew<vtkQuaternionInterpolator> vtk;
  vtk->SetInterpolationTypeToLinear();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    vtk->AddQuaternion(times[i], toVtk(keys[i]));
  }
  for (double t = 0.0; t <= 5.0; t += 0.0625) {
    std::size_t i = 0;
    while (i + 2 < times.size() && t >= times[i + 1]) {
      ++i;
    }
    const double u = std::min(1.0, (t - times[i]) / (times[i + 1] - times[i]));
    double v[4];
    vtk->InterpolateQuaternion(t, v);
    EXPECT_TRUE(sameRotation(slerpShortest(keys[i], keys[i + 1], u), fromVtk(v), 1e-13))
        << "t = " << t;
  }
}

// vtkQuaternionInterpolator's spline is squad with Shoemake's uniform controls
// (vtkQuaternion::InnerPoint), a_0 = q_0 on the first segment and b = q_n on
// the last, the segment parameter (t - t_i) / (t_{i+1} - t_i); it takes every
// slerp the short way and, in VTK 9.1, returns w converted "to degrees"
// (NormalizeWithAngleInDegrees: w * 180 / pi), which we undo. Our squad with
// keyTangent controls reduces to exactly that for uniform key times and
// one-sided end tangents, so they must agree. The only numerical difference:
// VTK falls back to unnormalised lerp when cos(theta) > 1 - 1e-6 (theta <
// 1.4e-3) inside the three slerps; on the arc that is an error of at most
// ~theta^3 ~ 3e-9, so 1e-8 is the justified tolerance (we measure 4e-12
// for these keys, which are 0.3..1.5 rad apart).
TEST(QuatInterp, UniformSquadMatchesVtkSpline) {
  const int n = 6;
  const auto keys = chainOfKeys(n, 5u, 1.5);
  vtkNew<vtkQuaternionInterpolator> vtk;
  vtk->SetInterpolationTypeToSpline();
  for (int i = 0; i < n; ++i) {
    vtk->AddQuaternion(i, toVtk(keys[static_cast<std::size_t>(i)]));
  }
  const auto key = [&](int i) {
    return keys[static_cast<std::size_t>(i)];
  };
  for (int i = 0; i + 1 < n; ++i) {
    const auto prev = i > 0 ? std::optional(key(i - 1)) : std::nullopt;
    const auto next = i + 2 < n ? std::optional(key(i + 2)) : std::nullopt;
    const Vec3 v0 = keyTangent(key(i), prev, 1.0, key(i + 1), 1.0);
    const Vec3 v1 = keyTangent(key(i + 1), key(i), 1.0, next, 1.0);
    const Quat a = squadOutgoingControl(key(i), key(i + 1), v0, 1.0);
    const Quat b = squadIncomingControl(key(i), key(i + 1), v1, 1.0);
    // The non-uniform controls are Shoemake's s_i here.
    if (prev) {
      EXPECT_TRUE(sameRotation(a, squadControl(*prev, key(i), key(i + 1)), 1e-14));
    } else {
      EXPECT_TRUE(sameRotation(a, key(i), 1e-15));
    }
    if (next) {
      EXPECT_TRUE(sameRotation(b, squadControl(key(i), key(i + 1), *next), 1e-14));
    } else {
      EXPECT_TRUE(sameRotation(b, key(i + 1), 1e-15));
    }
    for (double u = 0.0; u < 1.0; u += 0.05) {
      double v[4];
      vtk->InterpolateQuaternion(i + u, v);
      if (i + u > 0.0) {
        v[0] *= kPi / 180.0; // undo VTK 9.1's degrees on w (not applied at t <= t_0)
      }
      EXPECT_TRUE(sameRotation(squad(key(i), a, b, key(i + 1), u), fromVtk(v), 1e-8))
          << "t = " << i + u;
    }
  }
}

TEST(QuatInterp, SquadControlsGiveTheRequestedDerivative) {
  // The segment q0 -> q1 of duration h must leave q0 with dq/dt = q0 v0 and
  // reach q1 with q1 v1, for any h: that is what makes sessions C1.
  const auto keys = chainOfKeys(2, 9u, 1.2);
  const Vec3 v0(0.3, -0.2, 0.5), v1(-0.1, 0.4, 0.2);
  for (double h : {0.25, 1.0, 3.5}) {
    const Quat a = squadOutgoingControl(keys[0], keys[1], v0, h);
    const Quat b = squadIncomingControl(keys[0], keys[1], v1, h);
    const QuatCurve curve = [&](double t) {
      return squad(keys[0], a, b, keys[1], t / h);
    };
    // The step scales with h: the curve's higher derivatives grow as h shrinks.
    const double step = 1e-4 * h;
    EXPECT_TRUE(near(angularVelocity(curve, 0.0, step), 2.0 * v0, 1e-6)) << "h = " << h;
    EXPECT_TRUE(near(angularVelocity(curve, h, -step), 2.0 * v1, 1e-6)) << "h = " << h;
  }
}
