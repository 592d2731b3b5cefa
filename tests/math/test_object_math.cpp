// SPDX-License-Identifier: BSD-3-Clause
// (9.5) and (9.6): view-space object control, against direct computations
// with general inverses and GLM's own matrices.
#include "MathTestUtil.h"
#include "math/ObjectMath.h"
#include "math/Quaternion.h"
#include "math/Transforms.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>
#include <random>

namespace {
std::mt19937 rng(9506);
double uni(double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng);
}
qv::Vec3 randomVec(double s) {
  return {uni(-s, s), uni(-s, s), uni(-s, s)};
}
qv::Quat randomUnitQuat() {
  return qv::renormalize(qv::Quat(uni(-1, 1), uni(-1, 1), uni(-1, 1), uni(-1, 1)));
}
qv::Mat4 randomView() {
  // A look-at view matrix: rigid, like the camera's.
  const qv::Vec3 eye = randomVec(10), target = randomVec(2);
  return glm::lookAt(eye, target, glm::normalize(randomVec(1) + qv::Vec3(0, 2, 0)));
}
double maxDiff(const qv::Mat4& a, const qv::Mat4& b) {
  return qv::maxAbsDifference(a, b);
}
} // namespace

TEST(ObjectMath, ViewTransformIsTheReferenceProduct) {
  for (int i = 0; i < 2000; ++i) {
    const qv::Quat q = randomUnitQuat();
    const qv::Vec3 t = randomVec(3), c = randomVec(5);
    // (9.6) built independently from GLM: translate(t) translate(c) R(q*) translate(-c).
    const glm::dmat4 r = glm::mat4_cast(glm::conjugate(q));
    const glm::dmat4 expected = glm::translate(glm::dmat4(1), t) *
                                glm::translate(glm::dmat4(1), c) * r *
                                glm::translate(glm::dmat4(1), -c);
    EXPECT_LT(maxDiff(qv::objectViewTransform(q, t, c), expected), 1e-12);
  }
}

TEST(ObjectMath, WorldTransformMatchesTheGeneralInverse) {
  for (int i = 0; i < 2000; ++i) {
    const qv::Mat4 mView = randomView();
    const qv::Mat4 xView = qv::objectViewTransform(randomUnitQuat(), randomVec(2), randomVec(4));
    const qv::Mat4 direct = glm::inverse(mView) * xView * mView; // (9.5) with a general inverse
    EXPECT_LT(maxDiff(qv::objectWorldTransform(mView, xView), direct), 1e-9);
  }
}

TEST(ObjectMath, WorldTransformRefusesANonRigidView) {
  const qv::Mat4 scaled = qv::scaling({2, 1, 1});
  EXPECT_THROW(qv::objectWorldTransform(scaled, qv::Mat4(1.0)), std::invalid_argument);
}

TEST(ObjectMath, PureRotationKeepsTheCentreFixedInWorldSpace) {
  for (int i = 0; i < 2000; ++i) {
    const qv::Mat4 mView = randomView();
    const qv::Vec3 cWorld = randomVec(5);
    // The object may already carry any transform x0: its centre is given in world.
    const qv::Mat4 x0 =
        qv::translation(randomVec(2)) * qv::rotationY(uni(-3, 3)) * qv::scaling({1.5, 0.5, 2});
    const qv::Mat4 m = qv::manipulatedMatrix(x0, mView, randomUnitQuat(), qv::Vec3(0.0), cWorld);
    const qv::Vec3 movedCentre = qv::transformPoint(m * qv::inverseGeneral(x0), cWorld);
    EXPECT_LT(glm::length(movedCentre - cWorld), 1e-9);
  }
}

TEST(ObjectMath, TranslationMovesTheCentreByTheViewOffsetMappedToWorld) {
  for (int i = 0; i < 2000; ++i) {
    const qv::Mat4 mView = randomView();
    const qv::Vec3 cWorld = randomVec(5), t = randomVec(3);
    const qv::Mat4 m = qv::manipulatedMatrix(qv::Mat4(1.0), mView, randomUnitQuat(), t, cWorld);
    // The view-space offset t, as a world vector: R_view^T t.
    const qv::Vec3 worldOffset = glm::transpose(glm::dmat3(mView)) * t;
    EXPECT_LT(glm::length(qv::transformPoint(m, cWorld) - (cWorld + worldOffset)), 1e-9);
  }
}

TEST(ObjectMath, ComposesWithTheTransformTheObjectAlreadyHas) {
  const qv::Mat4 mView = randomView();
  const qv::Mat4 x0 = qv::translation({1, 2, 3}) * qv::rotationX(0.4);
  const qv::Quat q = qv::quatFromAxisAngle({0, 1, 0}, 0.3);
  const qv::Vec3 c = qv::transformPoint(x0, qv::Vec3(0.0));
  const qv::Mat4 m = qv::manipulatedMatrix(x0, mView, q, qv::Vec3(0.0), c);
  // The same as applying the world-space rotation after x0.
  const qv::Mat4 xWorld = qv::objectWorldTransform(
      mView, qv::objectViewTransform(q, qv::Vec3(0.0), qv::transformPoint(mView, c)));
  EXPECT_LT(maxDiff(m, xWorld * x0), 1e-12);
  // And no manipulation leaves x0 exactly as it was: nothing jumps on a new pick.
  EXPECT_LT(maxDiff(qv::manipulatedMatrix(x0, mView, qv::quatIdentity(), qv::Vec3(0.0), c), x0),
            1e-12);
}

TEST(ObjectMath, PanOffsetMatchesTheViewHeightAtThatDepth) {
  const qv::Vec3 o = qv::viewPanOffset(60, -30, 10.0, 30.0, 600, false, 0.0);
  const double perPixel = 2 * 10.0 * std::tan(glm::radians(15.0)) / 600;
  EXPECT_NEAR(o.x, 60 * perPixel, 1e-12);
  EXPECT_NEAR(o.y, -30 * perPixel, 1e-12);
  EXPECT_EQ(o.z, 0.0);
  const qv::Vec3 p = qv::viewPanOffset(60, 0, 10.0, 30.0, 600, true, 2.0);
  EXPECT_NEAR(p.x, 60 * 4.0 / 600, 1e-12);
}

TEST(ObjectMath, ZoomOffsetMovesAlongTheLineFromTheEyeAndNeverReachesIt) {
  const qv::Vec3 c(1, 2, -10), t(0.5, 0, 0);
  const qv::Vec3 t2 = qv::viewZoomOffset(c, t, 0.5, 0.01);
  EXPECT_LT(glm::length((c + t2) - 0.5 * (c + t)), 1e-12);
  qv::Vec3 tn = t;
  for (int i = 0; i < 2000; ++i) {
    tn = qv::viewZoomOffset(c, tn, 0.5, 0.01);
  }
  EXPECT_NEAR(glm::length(c + tn), 0.01, 1e-12);
  EXPECT_GT(glm::dot(c + tn, c + t), 0.0);
  EXPECT_EQ(qv::viewZoomOffset(c, t, 0.0, 0.01), t);
  EXPECT_EQ(qv::viewZoomOffset(c, t, std::nan(""), 0.01), t);
}
