// SPDX-License-Identifier: BSD-3-Clause
// Tests of session replay (data/session/SessionInterpolation.h): exact key frames,
// linear and smooth curves, C1 continuity at inner keys and across the seam
// of a closed loop, easing, objects, and the degenerate sessions.
#include "SessionTestUtil.h"
#include "math/QuatInterp.h"
#include "math/Transforms.h"
#include "session/SessionInterpolation.h"

#include <vtkNew.h>
#include <vtkQuaternion.h>
#include <vtkQuaternionInterpolator.h>

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>
#include <vector>

using namespace qv;
using namespace sessiontest;

namespace {

// Cameras that differ in every channel: rotation, centre, pan, zoom, angle.
CameraState cameraNumber(int i) {
  const double s = i;
  return camera(axisAngle(Vec3(0.3 + 0.2 * s, 1.0, -0.4 * s), 0.7 * s + 0.2),
                Vec3(0.5 * s, -0.3 * s * s, 1.0 + 0.1 * s), 4.0 + 0.5 * s,
                Vec3(0.2 * s, -0.1 * s, std::pow(-1.0, i) * 0.8), 30.0 + 5.0 * s);
}

Session sessionAt(const std::vector<double>& times, Interpolation mode) {
  Session s;
  for (std::size_t i = 0; i < times.size(); ++i) {
    addKeyframe(s, times[i], cameraNumber(static_cast<int>(i)));
    s.keyframes.back().interpolation = mode;
  }
  return s;
}

QuatCurve rotationOf(const Session& s) {
  return [&s](double t) {
    return sampleCamera(s, t).qRot;
  };
}
PointCurve eyeOf(const Session& s) {
  return [&s](double t) {
    return cameraFrame(sampleCamera(s, t)).eye;
  };
}

// Left and right derivatives at t agree: angular velocity and eye velocity.
void expectC1At(const Session& s, double t, const std::string& what) {
  const double h = 1e-4;
  const Vec3 wl = angularVelocity(rotationOf(s), t, -h), wr = angularVelocity(rotationOf(s), t, h);
  const Vec3 vl = velocity(eyeOf(s), t, -h), vr = velocity(eyeOf(s), t, h);
  EXPECT_GT(glm::length(wl), 1e-2) << what << ": the rotation should be moving";
  EXPECT_TRUE(near(wl, wr, 1e-6 * (1.0 + glm::length(wl)))) << what << " at t = " << t;
  EXPECT_TRUE(near(vl, vr, 1e-6 * (1.0 + glm::length(vl)))) << what << " at t = " << t;
}

} // namespace

TEST(SessionSample, EveryKeyframeTimeGivesItsKeyframe) {
  for (Interpolation mode :
       {Interpolation::Constant, Interpolation::Linear, Interpolation::Smooth}) {
    for (bool closed : {false, true}) {
      Session s = sessionAt({0.0, 0.4, 2.0, 2.5, 4.0}, mode);
      s.closed = closed;
      for (const Keyframe& k : s.keyframes) {
        EXPECT_TRUE(nearCamera(sampleCamera(s, k.time), k.camera, 1e-12));
        // And from a time computed the long way round (no exact hit).
        EXPECT_TRUE(nearCamera(sampleCamera(s, k.time + 1e-13), k.camera, 1e-10));
      }
      if (closed) { // one period later the first key frame comes back
        EXPECT_TRUE(nearCamera(sampleCamera(s, sessionDuration(s)), s.keyframes[0].camera, 1e-12));
      }
    }
  }
}

TEST(SessionSample, ConstantHoldsTheLeftKeyframe) {
  const Session s = sessionAt({0.0, 1.0, 3.0}, Interpolation::Constant);
  EXPECT_EQ(sampleCamera(s, 0.999), s.keyframes[0].camera);
  EXPECT_EQ(sampleCamera(s, 1.0), s.keyframes[1].camera);
  EXPECT_EQ(sampleCamera(s, 2.5), s.keyframes[1].camera);
  EXPECT_EQ(sampleCamera(s, 99.0), s.keyframes[2].camera); // open: the end holds
  EXPECT_EQ(sampleCamera(s, -5.0), s.keyframes[0].camera);
}

TEST(SessionSample, LinearMovesEachChannelAsSpecified) {
  Session s;
  const CameraState a = camera(quatIdentity(), Vec3(0, 0, 0), 2.0, Vec3(0, 0, 2.0), 20.0, true);
  const Vec3 axis = glm::normalize(Vec3(1, 1, 0));
  const CameraState b = camera(axisAngle(axis, 2.0), Vec3(4, -2, 6), 3.0, Vec3(1, -1, 13.0), 60.0);
  addKeyframe(s, 1.0, a);
  addKeyframe(s, 3.0, b);
  s.keyframes[0].interpolation = Interpolation::Linear;
  const CameraState mid = sampleCamera(s, 2.0);
  EXPECT_TRUE(sameRotation(mid.qRot, axisAngle(axis, 1.0), 1e-14)); // half the angle
  EXPECT_TRUE(near(mid.center, Vec3(2, -1, 3), 1e-14));
  EXPECT_NEAR(mid.t.x, 0.5, 1e-14);
  EXPECT_NEAR(mid.t.y, -0.5, 1e-14);
  // The eye distance z_eye + t_z moves geometrically: 4 -> 16 passes 8.
  EXPECT_NEAR(mid.zEye + mid.t.z, 8.0, 1e-13);
  EXPECT_NEAR(mid.zEye, std::sqrt(6.0), 1e-14);
  EXPECT_NEAR(mid.viewAngle, 40.0, 1e-13);
  EXPECT_TRUE(mid.parallel); // the left key frame's flag
  // Equal steps in time: equal rotation angles and equal zoom factors.
  for (int k = 0; k < 8; ++k) {
    const CameraState c0 = sampleCamera(s, 1.0 + k * 0.25), c1 = sampleCamera(s, 1.25 + k * 0.25);
    EXPECT_NEAR(rotationDistance(c0.qRot, c1.qRot), 2.0 / 8.0, 1e-13);
    EXPECT_NEAR((c1.zEye + c1.t.z) / (c0.zEye + c0.t.z), std::pow(4.0, 1.0 / 8.0), 1e-13);
  }
}

TEST(SessionSample, SmoothIsC1AtInnerKeysWithUniformTimes) {
  const Session s = sessionAt({0.0, 1.0, 2.0, 3.0, 4.0}, Interpolation::Smooth);
  for (int k = 1; k <= 3; ++k) {
    expectC1At(s, k, "uniform");
  }
}

TEST(SessionSample, SmoothIsC1AtInnerKeysWithNonUniformTimes) {
  const Session s = sessionAt({0.0, 0.4, 2.0, 2.5, 4.0}, Interpolation::Smooth);
  for (std::size_t k = 1; k <= 3; ++k) {
    expectC1At(s, s.keyframes[k].time, "non-uniform");
  }
}

TEST(SessionSample, SmoothRotationMatchesVtkSplineForUniformKeys) {
  // The whole sampler against vtkQuaternionInterpolator's squad (see
  // test_quat_interp.cpp for how VTK's spline is defined and why 1e-8; the
  // largest difference measured here is 8e-11).
  const Session s = sessionAt({0.0, 1.0, 2.0, 3.0, 4.0, 5.0}, Interpolation::Smooth);
  vtkNew<vtkQuaternionInterpolator> vtk;
  vtk->SetInterpolationTypeToSpline();
  for (const Keyframe& k : s.keyframes) {
    const Quat q = k.camera.qRot;
    vtk->AddQuaternion(k.time, vtkQuaterniond(q.w, q.x, q.y, q.z));
  }
  for (double t = 0.0; t <= 5.0; t += 1.0 / 32) {
    double v[4];
    vtk->InterpolateQuaternion(t, v);
    if (t > 0.0 && t < 5.0) {
      v[0] *= kPi / 180.0; // VTK 9.1 returns w "in degrees" off the end keys
    }
    EXPECT_TRUE(sameRotation(sampleCamera(s, t).qRot, Quat(v[0], v[1], v[2], v[3]), 1e-8))
        << "t = " << t;
  }
}

TEST(SessionSample, UniformSquadWouldNotBeC1AtNonUniformTimes) {
  // The check above can fail: squad with Shoemake's uniform controls s_i,
  // sampled at non-uniform times, jumps in angular velocity at a key.
  const std::vector<double> t{0.0, 0.4, 2.0};
  std::vector<Quat> q;
  for (int i = 0; i < 3; ++i) {
    q.push_back(cameraNumber(i).qRot);
  }
  const Quat s1 = squadControl(q[0], q[1], q[2]);
  const QuatCurve curve = [&](double time) {
    return time < t[1] ? squad(q[0], q[0], s1, q[1], time / t[1])
                       : squad(q[1], s1, q[2], q[2], (time - t[1]) / (t[2] - t[1]));
  };
  const Vec3 wl = angularVelocity(curve, t[1], -1e-4), wr = angularVelocity(curve, t[1], 1e-4);
  EXPECT_GT(glm::length(wl - wr), 0.1 * glm::length(wl));
}

TEST(SessionSample, ClosedLoopIsC0AndC1AcrossTheSeam) {
  Session s = sessionAt({0.0, 1.0, 2.5, 3.0}, Interpolation::Smooth);
  s.closed = true;
  s.closingDuration = 1.5;
  const double period = sessionDuration(s);
  ASSERT_DOUBLE_EQ(period, 4.5);
  // C0: approaching the end of the closing segment is approaching key 0.
  EXPECT_TRUE(nearCamera(sampleCamera(s, period - 1e-9), s.keyframes[0].camera, 1e-7));
  // C1 at the seam (both t0 and t0 + period) and at the last key, whose
  // neighbours wrap around.
  expectC1At(s, 0.0, "seam at t0");
  expectC1At(s, period, "seam at t0 + period");
  expectC1At(s, 3.0, "last key of the loop");
  // Periodic beyond one period.
  EXPECT_TRUE(nearCamera(sampleCamera(s, 1.7 + 2 * period), sampleCamera(s, 1.7), 1e-12));
}

TEST(SessionSample, EaseBringsTheMotionToRestAtTheEasedKeyframe) {
  for (Interpolation mode : {Interpolation::Linear, Interpolation::Smooth}) {
    Session s = sessionAt({0.0, 1.0, 2.0, 3.0}, mode);
    s.keyframes[1].ease = Ease::In;  // segment 1 -> 2 starts at rest
    s.keyframes[2].ease = Ease::Out; // segment 2 -> 3 comes to rest
    const double h = 1e-4;
    EXPECT_LT(glm::length(velocity(eyeOf(s), 1.0, h)), 1e-6);
    EXPECT_LT(glm::length(angularVelocity(rotationOf(s), 1.0, h)), 1e-6);
    EXPECT_LT(glm::length(velocity(eyeOf(s), 3.0, -h)), 1e-6);
    // The other end of an eased segment keeps its velocity, so the smooth
    // curve stays C1 at key 2.
    if (mode == Interpolation::Smooth) {
      expectC1At(s, 2.0, "between ease in and ease out");
    }
    EXPECT_GT(glm::length(velocity(eyeOf(s), 1.0, -h)), 1e-2); // arriving at key 1: moving
  }
  EXPECT_DOUBLE_EQ(easeParameter(Ease::InOut, 0.5), 0.5);
  for (Ease e : {Ease::None, Ease::In, Ease::Out, Ease::InOut}) {
    EXPECT_EQ(easeParameter(e, 0.0), 0.0);
    EXPECT_EQ(easeParameter(e, 1.0), 1.0);
    for (double u = 0.0; u < 1.0; u += 0.01) {
      EXPECT_LE(easeParameter(e, u), easeParameter(e, u + 0.01)) << "monotone";
    }
  }
}

TEST(SessionSample, EmptySessionIsRefused) {
  const Session s;
  EXPECT_THROW(sample(s, 0.0), std::invalid_argument);
  EXPECT_EQ(sessionDuration(s), 0.0);
  EXPECT_EQ(localTime(s, 3.0), 0.0);
}

TEST(SessionSample, OneKeyframeIsConstant) {
  for (bool closed : {false, true}) {
    Session s = sessionAt({2.0}, Interpolation::Smooth);
    s.closed = closed;
    for (double t : {-1.0, 2.0, 2.5, 10.0}) {
      EXPECT_TRUE(nearCamera(sampleCamera(s, t), s.keyframes[0].camera, 1e-12)) << t;
    }
  }
}

TEST(SessionSample, TwoEqualKeyframesDoNotMove) {
  for (Interpolation mode : {Interpolation::Linear, Interpolation::Smooth}) {
    Session s;
    addKeyframe(s, 0.0, cameraNumber(3));
    addKeyframe(s, 1.0, cameraNumber(3));
    addKeyframe(s, 2.0, cameraNumber(3));
    for (Keyframe& k : s.keyframes) {
      k.interpolation = mode;
    }
    for (double t = 0.0; t <= 2.0; t += 0.125) {
      EXPECT_TRUE(nearCamera(sampleCamera(s, t), cameraNumber(3), 1e-12)) << t;
    }
  }
}

TEST(SessionSample, KeyframesAtTheSameTimeMakeAJump) {
  Session s = sessionAt({0.0, 1.0, 1.0, 2.0}, Interpolation::Smooth);
  const CameraState before = sampleCamera(s, 1.0 - 1e-9), at = sampleCamera(s, 1.0);
  EXPECT_TRUE(nearCamera(before, s.keyframes[1].camera, 1e-6));
  EXPECT_TRUE(nearCamera(at, s.keyframes[2].camera, 1e-12)); // the later one
  for (double t = 0.0; t <= 2.0; t += 1.0 / 64) {
    const CameraState c = sampleCamera(s, t);
    EXPECT_TRUE(std::isfinite(c.qRot.w) && std::isfinite(c.t.z) && std::isfinite(c.center.x)) << t;
  }
  // After the jump the curve starts afresh from key 2 (one-sided tangent).
  EXPECT_TRUE(nearCamera(sampleCamera(s, 1.0 + 1e-9), s.keyframes[2].camera, 1e-6));
}

TEST(SessionSample, OppositeQuaternionsAreNoMotion) {
  for (Interpolation mode : {Interpolation::Linear, Interpolation::Smooth}) {
    CameraState a = cameraNumber(1), b = a, c = a;
    b.qRot = Quat(-a.qRot.w, -a.qRot.x, -a.qRot.y, -a.qRot.z);
    Session s;
    addKeyframe(s, 0.0, a);
    addKeyframe(s, 1.0, b);
    addKeyframe(s, 2.0, c);
    for (Keyframe& k : s.keyframes) {
      k.interpolation = mode;
    }
    for (double t = 0.0; t <= 2.0; t += 0.0625) {
      EXPECT_TRUE(sameRotation(sampleCamera(s, t).qRot, a.qRot, 1e-12)) << t;
    }
  }
}

TEST(SessionSample, UnsortedKeyframesAreRefused) {
  Session s = sessionAt({0.0, 1.0, 2.0}, Interpolation::Linear);
  s.keyframes[2].time = 0.5; // bypassing addKeyframe
  EXPECT_THROW(sample(s, 0.7), std::invalid_argument);
  EXPECT_THROW(sample(sessionAt({0.0}, Interpolation::Linear), std::nan("")),
               std::invalid_argument);
}

TEST(SessionObjects, RigidMatricesSlerpTheRotationAndLerpTheTranslation) {
  Session s = sessionAt({0.0, 2.0}, Interpolation::Linear);
  s.keyframes[0].objects[1] = translation(Vec3(0, 0, 0));
  s.keyframes[1].objects[1] = compose(translation(Vec3(2, 4, 0)), rotationZ(kPi / 2));
  s.keyframes[0].objects[2] = translation(Vec3(1, 1, 1));
  s.keyframes[0].objects[3] = scaling(Vec3(1, 1, 1));
  s.keyframes[1].objects[3] = compose(scaling(Vec3(3, 1, 1)), shearing(ShearPair::XY, 2));
  s.keyframes[1].objects[4] = translation(Vec3(5, 5, 5));
  const auto mid = sampleObjects(s, 1.0);
  EXPECT_LT(maxAbsDifference(mid.at(1), compose(translation(Vec3(1, 2, 0)), rotationZ(kPi / 4))),
            1e-14);
  EXPECT_EQ(mid.at(2), translation(Vec3(1, 1, 1))); // not keyed at the end: held
  // Not rigid: every entry moves linearly.
  const Mat4 expected =
      0.5 * (scaling(Vec3(1, 1, 1)) + compose(scaling(Vec3(3, 1, 1)), shearing(ShearPair::XY, 2)));
  EXPECT_LT(maxAbsDifference(mid.at(3), expected), 1e-15);
  EXPECT_EQ(mid.count(4), 0u); // appears at its first key frame
  EXPECT_EQ(sampleObjects(s, 2.0).at(4), translation(Vec3(5, 5, 5)));
}

TEST(SessionObjects, SmoothObjectMotionIsC1) {
  Session s = sessionAt({0.0, 0.5, 2.0, 3.0}, Interpolation::Smooth);
  for (std::size_t i = 0; i < s.keyframes.size(); ++i) {
    const double k = static_cast<double>(i);
    s.keyframes[i].objects[5] =
        compose(translation(Vec3(k * k, std::sin(k), 0.5 * k)), rotationY(0.8 * k));
  }
  const auto origin = [&s](double t) {
    return transformPoint(sampleObjects(s, t).at(5), Vec3(0.0));
  };
  const auto axis = [&s](double t) {
    return transformVector(sampleObjects(s, t).at(5), Vec3(1, 0, 0));
  };
  for (double t : {0.5, 2.0}) {
    EXPECT_TRUE(near(velocity(origin, t, -1e-4), velocity(origin, t, 1e-4), 1e-6)) << t;
    EXPECT_TRUE(near(velocity(axis, t, -1e-4), velocity(axis, t, 1e-4), 1e-6)) << t;
  }
  EXPECT_LT(maxAbsDifference(sampleObjects(s, 2.0).at(5), s.keyframes[2].objects.at(5)), 1e-12);
}
