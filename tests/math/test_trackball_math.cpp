// SPDX-License-Identifier: BSD-3-Clause
// Tests of the virtual trackball of reference section 9.3 (data/math/TrackballMath.h):
// the ball projection, the increment and its grab feel, the camera formulas
// (E, L-hat, v_up), the view matrix, pan, zoom and framing. Projections are
// checked with GLM's and VTK's own perspective and look-at matrices.
#include "MathTestUtil.h"
#include "math/Quaternion.h"
#include "math/TrackballMath.h"
#include "math/Transforms.h"

#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPerspectiveTransform.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <initializer_list>
#include <limits>
#include <utility>

using namespace qv;
using namespace qvtest;

namespace {

const Vec3 ex(1, 0, 0), ey(0, 1, 0), ez(0, 0, 1);

CameraState randomState(Rng& rng) {
  CameraState s;
  s.qRot = rng.unitQuat();
  s.center = rng.vec(10.0);
  s.zEye = rng.uniform(0.5, 50.0);
  s.t = Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-0.4, 10.0) * s.zEye);
  s.viewAngle = rng.uniform(10.0, 120.0);
  return s;
}

// A random display point of a w x h view, possibly somewhat outside it.
Vec3 randomBallVector(Rng& rng, int w, int h) {
  return projectToBall(rng.uniform(-0.2 * w, 1.2 * w), rng.uniform(-0.2 * h, 1.2 * h), w, h);
}

// Display pixel offset from the view centre of world point p, by GLM's own
// perspective matrix (vertical angle, aspect w/h) and VTK's look-at.
glm::dvec2 pixelOffset(const CameraFrame& f, double viewAngleDeg, const Vec3& p, int w, int h) {
  vtkNew<vtkPerspectiveTransform> view;
  const double eye[3] = {f.eye.x, f.eye.y, f.eye.z};
  const double focal[3] = {f.focal.x, f.focal.y, f.focal.z};
  const double up[3] = {f.up.x, f.up.y, f.up.z};
  view->SetupCamera(eye, focal, up);
  const Mat4 proj =
      glm::perspective(radians(viewAngleDeg), double(w) / h, 0.01 * f.distance, 100.0 * f.distance);
  const glm::dvec4 clip = proj * fromVtk(view->GetMatrix()) * glm::dvec4(p, 1.0);
  return glm::dvec2(clip.x / clip.w * w / 2.0, clip.y / clip.w * h / 2.0);
}

} // namespace

// ---- projectToBall ----

TEST(TrackballMath, ProjectToBallCentreIsViewAxis) {
  for (auto [w, h] : {std::pair{400, 400}, {640, 480}, {300, 900}, {1, 1}, {2, 1000}}) {
    for (double r : {0.5, 0.8, 1.0}) {
      EXPECT_TRUE(near(projectToBall(w / 2.0, h / 2.0, w, h, r), ez, 0.0)) << w << "x" << h;
    }
  }
  EXPECT_TRUE(near(projectToBall(320, 240, 640, 480), ez, 0.0)); // default radius
}

// x = (2px - w)/m, y = (2py - h)/m, m = min(w, h); z = sqrt(r^2 - d^2) inside
// d^2 <= r^2/2, r^2 / (2 sqrt(d^2)) outside; then normalized.
TEST(TrackballMath, ProjectToBallHandComputedPoints) {
  // 200 x 100, r 0.8: x = y = 0.2, d^2 = 0.08 (sphere): z = sqrt(0.56), |v| = 0.8.
  EXPECT_TRUE(
      near(projectToBall(110, 60, 200, 100, 0.8), Vec3(0.25, 0.25, std::sqrt(0.56) / 0.8), 1e-15));
  // 200 x 100, r 0.8: x = 1, y = 0, d^2 = 1 (hyperbola): z = 0.64 / 2 = 0.32.
  EXPECT_TRUE(
      near(projectToBall(150, 50, 200, 100, 0.8), Vec3(1, 0, 0.32) / std::sqrt(1.1024), 1e-15));
  // 100 x 300 (m = 100): x = 0, y = 0.6, d^2 = 0.36 > 0.32: z = 0.64 / 1.2.
  const double z = 0.64 / 1.2;
  EXPECT_TRUE(near(projectToBall(50, 180, 100, 300, 0.8), Vec3(0, 0.6, z) / std::sqrt(0.36 + z * z),
                   1e-15));
  // 400 x 400, r 1: x = 0.5, d^2 = 0.25 <= 0.5 (sphere): z = sqrt(0.75), already unit.
  EXPECT_TRUE(near(projectToBall(300, 200, 400, 400, 1.0), Vec3(0.5, 0, std::sqrt(0.75)), 1e-15));
  // Bottom-left corner (VTK display origin), r 1: x = y = -1, d^2 = 2: z = 1/(2 sqrt 2).
  const double zc = 1.0 / (2.0 * std::sqrt(2.0));
  EXPECT_TRUE(
      near(projectToBall(0, 0, 400, 400, 1.0), Vec3(-1, -1, zc) / std::sqrt(2.0 + zc * zc), 1e-15));
  // Default radius is 0.8; y grows upwards.
  EXPECT_TRUE(near(projectToBall(110, 60, 200, 100), projectToBall(110, 60, 200, 100, 0.8), 0.0));
  EXPECT_GT(projectToBall(100, 90, 200, 100).y, 0.0);
}

// The two sheets meet at d^2 = r^2/2 with the same z, so v does not jump.
TEST(TrackballMath, ProjectToBallContinuousAtRim) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const int w = rng.integer(50, 2000), h = rng.integer(50, 2000);
    const double r = rng.uniform(0.3, 1.2);
    const double m = std::min(w, h);
    const double theta = rng.uniform(0.0, 2.0 * kPi);
    const double rim = r / std::sqrt(2.0);
    auto at = [&](double d) {
      return projectToBall((d * std::cos(theta) * m + w) / 2.0, (d * std::sin(theta) * m + h) / 2.0,
                           w, h, r);
    };
    const Vec3 inside = at(rim * (1.0 - 1e-9)), outside = at(rim * (1.0 + 1e-9));
    ASSERT_TRUE(near(inside, outside, 1e-6)) << "r " << r << " view " << w << "x" << h;
    // On the rim the z of the unnormalized point is r / sqrt(2): v is at 45 degrees.
    ASSERT_NEAR(inside.z, std::sqrt(0.5), 1e-6);
  }
}

TEST(TrackballMath, ProjectToBallIsAlwaysAFiniteUnitFrontVector) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const int w = rng.integer(1, 3000), h = rng.integer(1, 3000);
    const double px = rng.uniform(-w, 2.0 * w), py = rng.uniform(-h, 2.0 * h);
    const Vec3 v = projectToBall(px, py, w, h);
    ASSERT_TRUE(isUnit(v, 1e-15)) << px << ", " << py;
    ASSERT_GT(v.z, 0.0);
    ASSERT_EQ(v.x > 0.0, 2.0 * px - w > 0.0);
    ASSERT_EQ(v.y > 0.0, 2.0 * py - h > 0.0);
  }
  // A cursor far outside tends to a direction in the view plane.
  for (double far : {1e4, 1e8, 1e15, -1e12}) {
    const Vec3 v = projectToBall(far, 0.3 * far, 640, 480);
    EXPECT_TRUE(isUnit(v, 1e-15)) << far;
    EXPECT_GT(v.z, 0.0) << far;
    EXPECT_LT(v.z, 1e-3) << far;
  }
  EXPECT_TRUE(isUnit(projectToBall(5, 5, 0, 0), 1e-15)); // an empty view still works
}

// ---- the increment ----

// The grab-feel swap: the increment is (9.4) from v2 to v1.
TEST(TrackballMath, IncrementRotatesV2OntoV1) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const Vec3 v1 = randomBallVector(rng, 800, 600), v2 = randomBallVector(rng, 800, 600);
    const Quat inc = trackballIncrement(v1, v2);
    ASSERT_TRUE(isUnit(inc, 1e-12));
    ASSERT_TRUE(near(rotate(inc, v2), v1, 1e-12)) << "sample " << k;
  }
}

// With E = q (d e_z) q* + L, the camera direction v maps to world direction
// rotate(q, v). The world point seen along v1 before the drag is seen along v2
// after it: the model follows the cursor.
TEST(TrackballMath, DragKeepsTheGrabbedPointUnderTheCursor) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const Quat q = rng.unitQuat();
    const Vec3 v1 = randomBallVector(rng, 800, 600), v2 = randomBallVector(rng, 800, 600);
    const Quat after = applyIncrement(q, trackballIncrement(v1, v2));
    ASSERT_TRUE(near(rotate(after, v2), rotate(q, v1), 1e-12)) << "sample " << k;
    // The same through the camera frame: the view-space vectors, rebuilt in
    // world space from the frames' axes (GLM rotates them independently).
    CameraState s;
    s.qRot = q;
    CameraState s2 = s;
    s2.qRot = after;
    const CameraFrame f = cameraFrame(s), f2 = cameraFrame(s2);
    const Vec3 r1 = glm::rotate(q, ex), r2 = glm::rotate(after, ex);
    const Vec3 b1 = glm::normalize(f.eye - f.focal), b2 = glm::normalize(f2.eye - f2.focal);
    const Vec3 w1 = v1.x * r1 + v1.y * f.up + v1.z * b1;
    const Vec3 w2 = v2.x * r2 + v2.y * f2.up + v2.z * b2;
    ASSERT_TRUE(near(w1, w2, 1e-12)) << "sample " << k;
  }
}

// q_rot := q_rot q_inc, renormalized (9.3), i.e. the increment in view space.
TEST(TrackballMath, ApplyIncrementIsRightProductRenormalized) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const Quat q = rng.unitQuat(), inc = rng.unitQuat();
    ASSERT_TRUE(near(applyIncrement(q, inc), glm::normalize(q * inc), 1e-14)) << "sample " << k;
    const double scale = rng.uniform(0.5, 2.0); // a drifted q comes back to unit
    const Quat drifted(q.w * scale, q.x * scale, q.y * scale, q.z * scale);
    ASSERT_TRUE(isUnit(applyIncrement(drifted, inc), 1e-15));
    ASSERT_TRUE(near(applyIncrement(drifted, inc), glm::normalize(q * inc), 1e-14));
  }
  const Quat q = rng.unitQuat();
  EXPECT_TRUE(near(applyIncrement(q, quatIdentity()), q, 1e-15));
}

TEST(TrackballMath, DragThereAndBackReturnsToStart) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const Quat q0 = rng.unitQuat();
    const int w = rng.integer(100, 2000), h = rng.integer(100, 2000);
    const Vec3 a = randomBallVector(rng, w, h), b = randomBallVector(rng, w, h);
    const Quat q1 = applyIncrement(q0, trackballIncrement(a, b));
    const Quat q2 = applyIncrement(q1, trackballIncrement(b, a));
    ASSERT_TRUE(near(q2, q0, 1e-12)) << "sample " << k;
  }
}

TEST(TrackballMath, AMillionIncrementsStayUnit) {
  Rng rng;
  Quat q = rng.unitQuat();
  double worst = 0.0;
  for (int k = 0; k < 1000000; ++k) {
    const Vec3 v1 = randomBallVector(rng, 640, 480), v2 = randomBallVector(rng, 640, 480);
    q = applyIncrement(q, trackballIncrement(v1, v2));
    worst = std::max(worst, std::abs(length(q) - 1.0));
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_TRUE(finite(q));
}

// ---- the camera formulas of 9.3 ----

TEST(TrackballMath, CameraFrameOfIdentityState) {
  CameraState s;
  s.center = Vec3(1, -2, 3);
  s.zEye = 7.5;
  const CameraFrame f = cameraFrame(s);
  EXPECT_TRUE(near(f.eye, s.center + Vec3(0, 0, 7.5), 0.0));
  EXPECT_TRUE(near(f.focal, s.center, 0.0));
  EXPECT_TRUE(near(f.up, ey, 0.0));
  EXPECT_DOUBLE_EQ(f.distance, 7.5);
  EXPECT_NEAR(f.parallelScale, 7.5 * std::tan(radians(30.0) / 2.0), 1e-14);
}

// v_up = q e_y q*, L-hat = L + t_y v_up + t_x q e_x q*, E = q((z_eye + t_z) e_z) q* + L-hat.
TEST(TrackballMath, CameraFrameMatchesTheReferenceFormulas) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const CameraState s = randomState(rng);
    const Quat q = s.qRot;
    const CameraFrame f = cameraFrame(s);
    const Vec3 up = glm::rotate(q, ey), right = glm::rotate(q, ex), back = glm::rotate(q, ez);
    ASSERT_TRUE(near(f.up, up, 1e-14)) << "sample " << k;
    ASSERT_TRUE(near(f.focal, s.center + s.t.y * up + s.t.x * right, 1e-12)) << "sample " << k;
    ASSERT_TRUE(near(f.eye, f.focal + (s.zEye + s.t.z) * back, 1e-11)) << "sample " << k;
    ASSERT_NEAR(f.distance, s.zEye + s.t.z, 1e-13);
    ASSERT_NEAR(glm::length(f.eye - f.focal), s.zEye + s.t.z, 1e-11);
    const Vec3 viewDir = glm::normalize(f.focal - f.eye);
    ASSERT_TRUE(near(viewDir, -back, 1e-12));
    ASSERT_NEAR(glm::dot(f.up, viewDir), 0.0, 1e-12);
    ASSERT_NEAR(f.parallelScale, f.distance * std::tan(radians(s.viewAngle) / 2.0), 1e-11);
    // A slightly non-unit q_rot still gives an orthonormal frame.
    CameraState drifted = s;
    drifted.qRot = Quat(q.w * 1.01, q.x * 1.01, q.y * 1.01, q.z * 1.01);
    ASSERT_TRUE(near(cameraFrame(drifted).up, up, 1e-14));
  }
}

// A rigid look-at: the eye to the origin, L to (0, 0, -distance), up to +y.
TEST(TrackballMath, ViewMatrixIsRigidAndMatchesVtkLookAt) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const CameraState s = randomState(rng);
    const CameraFrame f = cameraFrame(s);
    const Mat4 v = viewMatrix(f);
    ASSERT_TRUE(isAffine(v));
    ASSERT_TRUE(isOrthonormal(linearPart(v), 1e-12));
    ASSERT_NEAR(glm::determinant(linearPart(v)), 1.0, 1e-12);
    const double scale = 1.0 + glm::length(f.eye);
    ASSERT_TRUE(near(transformPoint(v, f.eye), Vec3(0.0), 1e-13 * scale));
    ASSERT_TRUE(near(transformPoint(v, f.focal), Vec3(0, 0, -f.distance), 1e-12 * scale));
    ASSERT_TRUE(near(transformVector(v, f.up), ey, 1e-12));
    // VTK's own look-at.
    vtkNew<vtkPerspectiveTransform> vt;
    const double eye[3] = {f.eye.x, f.eye.y, f.eye.z};
    const double focal[3] = {f.focal.x, f.focal.y, f.focal.z};
    const double up[3] = {f.up.x, f.up.y, f.up.z};
    vt->SetupCamera(eye, focal, up);
    ASSERT_TRUE(near(v, fromVtk(vt->GetMatrix()), 1e-12 * scale)) << "sample " << k;
    // Its inverse is the camera's pose: rotation q_rot placed at the eye.
    const auto pose = inverseOrthonormal(v);
    ASSERT_TRUE(pose.has_value());
    ASSERT_TRUE(near(*pose, affine(glm::mat3_cast(s.qRot), f.eye), 1e-12 * scale))
        << "sample " << k;
  }
}

// ---- pan ----

TEST(TrackballMath, WorldPerPixelIsViewHeightOverPixels) {
  CameraState s;
  s.zEye = 10.0;
  s.viewAngle = 90.0; // tan(45 deg) = 1: the view is 2 * 10 world units tall
  EXPECT_NEAR(worldPerPixel(s, 500), 20.0 / 500.0, 1e-15);
  s.t.z = -5.0;
  EXPECT_NEAR(worldPerPixel(s, 500), 10.0 / 500.0, 1e-15);
  s.viewAngle = 60.0;
  EXPECT_NEAR(worldPerPixel(s, 100), 2.0 * 5.0 * std::tan(radians(30.0)) / 100.0, 1e-15);
}

TEST(TrackballMath, PanMovesTheFocalPointAgainstTheCursor) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const CameraState s = randomState(rng);
    const int h = rng.integer(100, 2000);
    const double dx = rng.uniform(-300, 300), dy = rng.uniform(-300, 300);
    const CameraState p = pan(s, dx, dy, h);
    const CameraFrame f = cameraFrame(s), g = cameraFrame(p);
    const Vec3 right = glm::rotate(s.qRot, ex), up = glm::rotate(s.qRot, ey);
    const Vec3 move = -(dx * right + dy * up) * worldPerPixel(s, h);
    const double scale = 1.0 + glm::length(move) + glm::length(f.focal);
    ASSERT_TRUE(near(g.focal - f.focal, move, 1e-12 * scale)) << "sample " << k;
    ASSERT_TRUE(near(g.eye - f.eye, move, 1e-12 * (scale + glm::length(f.eye))));
    ASSERT_EQ(p.qRot, s.qRot);
    ASSERT_EQ(p.center, s.center);
    ASSERT_EQ(p.t.z, s.t.z);
    ASSERT_EQ(p.zEye, s.zEye);
  }
}

// A point at the depth of L under the cursor stays under it, as seen through
// GLM's perspective projection.
TEST(TrackballMath, PanKeepsAPointAtFocalDepthUnderTheCursor) {
  Rng rng;
  for (int k = 0; k < 1000; ++k) {
    const CameraState s = randomState(rng);
    const int w = rng.integer(100, 2000), h = rng.integer(100, 2000);
    const CameraFrame f = cameraFrame(s);
    const double ox = rng.uniform(-0.4 * w, 0.4 * w), oy = rng.uniform(-0.4 * h, 0.4 * h);
    const Vec3 right = glm::rotate(s.qRot, ex);
    const Vec3 p = f.focal + (ox * right + oy * f.up) * worldPerPixel(s, h);
    const glm::dvec2 before = pixelOffset(f, s.viewAngle, p, w, h);
    ASSERT_NEAR(before.x, ox, 1e-6) << "sample " << k;
    ASSERT_NEAR(before.y, oy, 1e-6) << "sample " << k;
    const double dx = rng.uniform(-0.1 * w, 0.1 * w), dy = rng.uniform(-0.1 * h, 0.1 * h);
    const glm::dvec2 after = pixelOffset(cameraFrame(pan(s, dx, dy, h)), s.viewAngle, p, w, h);
    ASSERT_NEAR(after.x, ox + dx, 1e-6) << "sample " << k;
    ASSERT_NEAR(after.y, oy + dy, 1e-6) << "sample " << k;
  }
}

// ---- zoom ----

TEST(TrackballMath, ZoomScalesTheEyeDistance) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const CameraState s = randomState(rng);
    const double factor = rng.uniform(0.5, 2.0);
    const CameraState z = zoom(s, factor);
    const CameraFrame f = cameraFrame(s), g = cameraFrame(z);
    ASSERT_NEAR(g.distance, f.distance * factor, 1e-12 * f.distance);
    ASSERT_TRUE(near(g.focal, f.focal, 0.0)); // L does not move
    ASSERT_TRUE(near(g.up, f.up, 0.0));
    ASSERT_TRUE(near(glm::normalize(g.focal - g.eye), glm::normalize(f.focal - f.eye), 1e-12));
    ASSERT_EQ(z.qRot, s.qRot);
    ASSERT_EQ(z.t.x, s.t.x);
    ASSERT_EQ(z.t.y, s.t.y);
    const CameraFrame back = cameraFrame(zoom(z, 1.0 / factor));
    ASSERT_NEAR(back.distance, f.distance, 1e-12 * f.distance);
  }
}

TEST(TrackballMath, ZoomNeverReachesOrCrossesTheFocalPoint) {
  Rng rng;
  for (int k = 0; k < 1000; ++k) {
    const CameraState s = randomState(rng);
    const CameraFrame f = cameraFrame(s);
    const double minDistance = kMinDistanceFraction * s.zEye;
    const CameraFrame tiny = cameraFrame(zoom(s, 1e-9));
    ASSERT_GT(tiny.distance, 0.0);
    ASSERT_GE(tiny.distance, minDistance * (1.0 - 1e-9)) << "sample " << k;
    CameraState z = s;
    for (int i = 0; i < 200; ++i) {
      z = zoom(z, 0.5);
    }
    const CameraFrame g = cameraFrame(z);
    ASSERT_GT(g.distance, 0.0);
    ASSERT_GE(g.distance, minDistance * (1.0 - 1e-9));
    ASSERT_GT(glm::dot(g.eye - g.focal, f.eye - f.focal), 0.0); // same side of L
    ASSERT_TRUE(near(glm::normalize(g.focal - g.eye), glm::normalize(f.focal - f.eye), 1e-6));
  }
}

TEST(TrackballMath, ZoomIgnoresInvalidFactors) {
  Rng rng;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 100; ++k) {
    const CameraState s = randomState(rng);
    for (double bad : {0.0, -0.0, -1.0, -inf, nan, inf}) {
      ASSERT_EQ(zoom(s, bad), s) << bad;
    }
    // Factor 1 keeps the distance (t_z may round by an ulp: (z_eye + t_z) - z_eye).
    ASSERT_NEAR(zoom(s, 1.0).t.z, s.t.z, 1e-12 * (s.zEye + std::abs(s.t.z)));
  }
}

// Dragging up by the full height brings the eye 4x closer, symmetric in log.
TEST(TrackballMath, ZoomFactorForDrag) {
  EXPECT_DOUBLE_EQ(zoomFactorForDrag(0.0, 600), 1.0);
  EXPECT_DOUBLE_EQ(zoomFactorForDrag(600.0, 600), 0.25);
  EXPECT_DOUBLE_EQ(zoomFactorForDrag(-600.0, 600), 4.0);
  EXPECT_DOUBLE_EQ(zoomFactorForDrag(300.0, 600), 0.5);
  Rng rng;
  for (int k = 0; k < 1000; ++k) {
    const double dy = rng.uniform(-2000, 2000);
    const int h = rng.integer(1, 2000);
    ASSERT_NEAR(zoomFactorForDrag(dy, h) * zoomFactorForDrag(-dy, h), 1.0, 1e-12);
    ASSERT_GT(zoomFactorForDrag(dy, h), 0.0);
  }
  EXPECT_TRUE(std::isfinite(zoomFactorForDrag(10.0, 0)));
}

// ---- orientation and framing ----

TEST(TrackballMath, OrientationLookingAlong) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const Vec3 dir = rng.unitVector() * rng.uniform(0.1, 10.0);
    const Vec3 hint = rng.unitVector();
    if (glm::length(glm::cross(glm::normalize(dir), hint)) < 1e-3) {
      continue;
    }
    const Quat q = orientationLookingAlong(dir, hint);
    ASSERT_TRUE(isUnit(q, 1e-12));
    ASSERT_TRUE(near(-glm::rotate(q, ez), glm::normalize(dir), 1e-12)) << "sample " << k;
    const Vec3 up = glm::rotate(q, ey);
    ASSERT_GT(glm::dot(up, hint), 0.0);
    ASSERT_NEAR(glm::dot(glm::rotate(q, ex), hint), 0.0, 1e-12); // up in span(dir, hint)
  }
  // Up parallel to the view direction is replaced by some valid up.
  for (const Vec3& d : {ey, -ey, ez, Vec3(0.0, -3.0, 0.0)}) {
    const Quat q = orientationLookingAlong(d, glm::normalize(d));
    ASSERT_TRUE(isUnit(q, 1e-12));
    EXPECT_TRUE(near(-glm::rotate(q, ez), glm::normalize(d), 1e-12)) << str(d);
  }
}

// The whole sphere projects inside the view, and it is not framed tiny.
TEST(TrackballMath, FitSphereFitsInsideTheViewAngle) {
  Rng rng;
  for (int k = 0; k < 500; ++k) {
    CameraState s = randomState(rng);
    const Vec3 c = rng.vec(100.0);
    const double r = rng.uniform(0.01, 100.0);
    const double aspect = rng.uniform(0.3, 3.0);
    const CameraState fit = fitSphere(s, c, r, aspect);
    ASSERT_EQ(fit.qRot, s.qRot);
    ASSERT_EQ(fit.viewAngle, s.viewAngle);
    ASSERT_EQ(fit.parallel, s.parallel);
    const CameraFrame f = cameraFrame(fit);
    ASSERT_TRUE(near(f.focal, c, 1e-12 * (1.0 + glm::length(c))));
    // The sphere's angular radius asin(r / d) within both half view angles.
    const double half = radians(s.viewAngle) / 2.0;
    const double halfH = std::atan(std::tan(half) * aspect);
    const double angular = std::asin(r / f.distance);
    ASSERT_LE(angular, half) << "sample " << k;
    ASSERT_LE(angular, halfH) << "sample " << k;
    ASSERT_GE(angular, 0.8 * std::min(half, halfH)) << "sample " << k; // but not tiny
    // Parallel projection: the half height, and half width, cover r.
    ASSERT_GE(f.parallelScale, r);
    ASSERT_GE(f.parallelScale * aspect, r);
    // Points of the sphere through VTK's perspective and look-at.
    vtkNew<vtkPerspectiveTransform> proj;
    proj->Perspective(s.viewAngle, aspect, 0.01 * f.distance, 100.0 * f.distance);
    const double eye[3] = {f.eye.x, f.eye.y, f.eye.z};
    const double focal[3] = {f.focal.x, f.focal.y, f.focal.z};
    const double up[3] = {f.up.x, f.up.y, f.up.z};
    proj->SetupCamera(eye, focal, up); // PreMultiply: projection * view
    for (int i = 0; i < 100; ++i) {
      const Vec3 p = c + r * rng.unitVector();
      const double in[3] = {p.x, p.y, p.z};
      double ndc[3];
      proj->TransformPoint(in, ndc);
      ASSERT_LE(std::abs(ndc[0]), 1.0) << "sample " << k;
      ASSERT_LE(std::abs(ndc[1]), 1.0) << "sample " << k;
    }
  }
  // A degenerate radius still gives a usable camera.
  const CameraFrame f = cameraFrame(fitSphere(CameraState{}, Vec3(0.0), 0.0));
  EXPECT_GT(f.distance, 0.0);
  EXPECT_TRUE(finite(f.eye));
}
