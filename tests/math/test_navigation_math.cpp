// SPDX-License-Identifier: BSD-3-Clause
// Navigation beyond the reference (data/math/NavigationMath.h): anchored
// rotation, the turntable, roll, key turns and zoom towards the cursor,
// checked against GLM's own rotations and projections.
#include "MathTestUtil.h"
#include "math/NavigationMath.h"
#include "math/Quaternion.h"
#include "math/TrackballMath.h"

using namespace qvtest;
using qv::CameraState;

namespace {

// Where a world point lands in a w x h view of state s (display pixels,
// origin bottom-left), through GLM's lookAt and perspective.
glm::dvec2 project(const CameraState& s, const Vec3& p, int w, int h) {
  const qv::CameraFrame f = qv::cameraFrame(s);
  const Mat4 view = glm::lookAt(f.eye, f.focal, f.up);
  const Mat4 proj = glm::perspective(radians(s.viewAngle), double(w) / h, 0.01, 1e4);
  const glm::dvec4 c = proj * view * glm::dvec4(p, 1.0);
  return {(c.x / c.w + 1) * w / 2, (c.y / c.w + 1) * h / 2};
}

// The world point at L's depth under display pixel (x, y).
Vec3 unproject(const CameraState& s, double x, double y, int w, int h) {
  const qv::CameraFrame f = qv::cameraFrame(s);
  const Vec3 right = qv::rotate(s.qRot, Vec3(1, 0, 0)), up = qv::rotate(s.qRot, Vec3(0, 1, 0));
  const double k = qv::worldPerPixel(s, h);
  return f.focal + (x - w / 2.0) * k * right + (y - h / 2.0) * k * up;
}

CameraState someCamera(Rng& rng) {
  CameraState s;
  s.qRot = rng.unitQuat();
  s.center = rng.vec(3);
  s.zEye = rng.uniform(2, 20);
  s.t = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  return s;
}

} // namespace

TEST(NavigationMath, ModeNamesRoundTrip) {
  for (auto m :
       {qv::RotationMode::Incremental, qv::RotationMode::Anchored, qv::RotationMode::Turntable}) {
    EXPECT_EQ(qv::rotationModeFromName(qv::rotationModeName(m)), m);
  }
  EXPECT_FALSE(qv::rotationModeFromName("arcball").has_value());
}

TEST(NavigationMath, AnchoredDependsOnlyOnWhereTheDragIs) {
  Rng rng;
  for (int i = 0; i < 500; ++i) {
    const Quat q0 = rng.unitQuat();
    const Vec3 a = qv::projectToBall(rng.uniform(0, 800), rng.uniform(0, 600), 800, 600);
    const Vec3 b = qv::projectToBall(rng.uniform(0, 800), rng.uniform(0, 600), 800, 600);
    // Back at the press point: exactly the press orientation.
    EXPECT_LT(maxAbs(qv::anchoredRotation(q0, a, a), q0), 1e-15);
    // The model point seen at the press is seen at the cursor: (9.4) from
    // the press point, R_now b = R_0 a.
    const Quat q = qv::anchoredRotation(q0, a, b);
    EXPECT_LT(maxAbs(qv::rotate(q, b), qv::rotate(q0, a)), 1e-12);
  }
}

TEST(NavigationMath, TurntableKeepsUpVerticalAndNeverFlips) {
  Rng rng;
  const Vec3 up0 = rng.unitVector();
  // A start whose screen up is up0.
  Quat q = qv::orientationLookingAlong(glm::cross(up0, rng.unitVector()), up0);
  for (int i = 0; i < kSamples; ++i) {
    q = qv::turntableRotation(q, up0, rng.uniform(-1, 1), rng.uniform(-2, 2));
    const Vec3 right = qv::rotate(q, Vec3(1, 0, 0)), up = qv::rotate(q, Vec3(0, 1, 0));
    ASSERT_LT(std::abs(glm::dot(right, up0)), 1e-9) << "step " << i;
    ASSERT_GT(glm::dot(up, up0), 0.0) << "flipped at step " << i;
    const double phi = std::acos(std::clamp(glm::dot(qv::rotate(q, Vec3(0, 0, 1)), up0), -1., 1.));
    ASSERT_GE(phi, qv::kTurntablePoleMargin - 1e-12);
    ASSERT_LE(phi, kPi - qv::kTurntablePoleMargin + 1e-12);
  }
}

TEST(NavigationMath, TurntableAzimuthTurnsTheEyeAboutUp) {
  // Looking along -z with y up: azimuth a turns the eye about +y by a;
  // elevation e lowers it by e.
  const Quat q = qv::turntableRotation(qv::quatIdentity(), Vec3(0, 1, 0), radians(30), 0.0);
  EXPECT_LT(
      maxAbs(qv::rotate(q, Vec3(0, 0, 1)), Vec3(std::sin(radians(30)), 0, std::cos(radians(30)))),
      1e-12);
  const Quat e = qv::turntableRotation(qv::quatIdentity(), Vec3(0, 1, 0), 0.0, radians(20));
  EXPECT_NEAR(qv::rotate(e, Vec3(0, 0, 1)).y, -std::sin(radians(20)), 1e-12);
}

TEST(NavigationMath, ScreenTurnsAreExactAngles) {
  for (double deg : {1.0, 15.0, 45.0, 90.0}) {
    for (auto d : {glm::dvec2(1, 0), glm::dvec2(-1, 0), glm::dvec2(0, 3), glm::dvec2(1, -1)}) {
      const Quat inc = qv::screenTurnIncrement(d.x, d.y, radians(deg));
      EXPECT_NEAR(degrees(qv::quatAngle(inc)), deg, 1e-9);
      // The axis lies in the screen plane, across the direction.
      const Vec3 axis = glm::normalize(qv::quatVector(inc));
      EXPECT_NEAR(axis.z, 0.0, 1e-12);
      EXPECT_NEAR(axis.x * d.x + axis.y * d.y, 0.0, 1e-12);
    }
  }
  EXPECT_LT(maxAbs(qv::screenTurnIncrement(0, 0, 1.0), qv::quatIdentity()), 0.0 + 1e-300);
}

TEST(NavigationMath, RollTurnsTheSceneCounterClockwiseOnScreen) {
  Rng rng;
  const int w = 800, h = 600;
  for (int i = 0; i < 200; ++i) {
    CameraState s = someCamera(rng);
    s.t = Vec3(0.0); // the view centre is L, the roll's centre
    const Vec3 p = unproject(s, rng.uniform(0, w), rng.uniform(0, h), w, h);
    const double angle = rng.uniform(-3, 3);
    CameraState r = s;
    r.qRot = qv::applyIncrement(s.qRot, qv::rollIncrement(angle));
    const glm::dvec2 a = project(s, p, w, h), b = project(r, p, w, h);
    EXPECT_NEAR(qv::sweptAngle(w / 2.0, h / 2.0, a.x, a.y, b.x, b.y),
                std::remainder(angle, 2 * kPi), 1e-7);
  }
}

TEST(NavigationMath, SweptAngleIsSignedAndZeroAtTheCentre) {
  EXPECT_NEAR(qv::sweptAngle(0, 0, 1, 0, 0, 1), kPi / 2, 1e-15);
  EXPECT_NEAR(qv::sweptAngle(0, 0, 0, 1, 1, 0), -kPi / 2, 1e-15);
  EXPECT_EQ(qv::sweptAngle(5, 5, 5, 5, 9, 9), 0.0);
}

TEST(NavigationMath, ZoomTowardsKeepsThePointUnderTheCursor) {
  Rng rng;
  const int w = 800, h = 600;
  for (int i = 0; i < 500; ++i) {
    const CameraState s = someCamera(rng);
    const double x = rng.uniform(0, w), y = rng.uniform(0, h);
    const Vec3 p = unproject(s, x, y, w, h);
    ASSERT_LT(glm::length(project(s, p, w, h) - glm::dvec2(x, y)), 1e-6);
    const double factor = rng.uniform(0.5, 1.5);
    const CameraState z = qv::zoomTowards(s, factor, x - w / 2.0, y - h / 2.0, h);
    EXPECT_LT(glm::length(project(z, p, w, h) - glm::dvec2(x, y)), 1e-6) << "step " << i;
    // The eye moved by the factor towards (or away from) the point's depth.
    EXPECT_NEAR(z.zEye + z.t.z, factor * (s.zEye + s.t.z), 1e-9);
  }
}

TEST(NavigationMath, ZoomTowardsNeverReachesThePoint) {
  CameraState s;
  s.zEye = 10;
  CameraState z = s;
  for (int i = 0; i < 10000; ++i) {
    z = qv::zoomTowards(z, 0.5, 100, -50, 600);
  }
  EXPECT_GT(z.zEye + z.t.z, 0.0);
  EXPECT_TRUE(finite(z.t));
}
