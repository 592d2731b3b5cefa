// SPDX-License-Identifier: BSD-3-Clause
// Tests of the quaternion algebra of reference section 9.1 (data/math/Quaternion.h):
// the product, (9.2) rotation, (9.3) matrix and (9.4) rotation between two
// directions, against GLM's quaternions and vtkMath over seeded random inputs.
#include "MathTestUtil.h"
#include "math/Quaternion.h"
#include "math/Transforms.h"

#include <vtkMath.h>

#include <glm/gtx/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <initializer_list>
#include <limits>

using namespace qv;
using namespace qvtest;

namespace {

// A random quaternion of any length (the product is bilinear, norm-free).
Quat anyQuat(Rng& rng) {
  return Quat(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
}

// The angle between two directions, well conditioned everywhere (acos is not
// near 0 and pi).
double angleBetween(const Vec3& s, const Vec3& t) {
  return std::atan2(glm::length(glm::cross(s, t)), glm::dot(s, t));
}

// Checks every property (9.4) promises for rotationBetween(s, t).
::testing::AssertionResult rotatesOnto(const Vec3& s, const Vec3& t, double tol) {
  const Quat q = rotationBetween(s, t);
  const Vec3 sh = glm::normalize(s), th = glm::normalize(t);
  if (!finite(q)) {
    return ::testing::AssertionFailure() << "not finite: " << str(q);
  }
  if (auto unit = isUnit(q, 1e-12); !unit) {
    return unit;
  }
  if (auto onto = near(rotate(q, sh), th, tol); !onto) {
    return onto << "\n s = " << str(s) << ", t = " << str(t);
  }
  const double angle = quatAngle(q);
  if (!(std::abs(angle - angleBetween(sh, th)) <= std::max(tol, 1e-12))) {
    return ::testing::AssertionFailure() << "angle " << angle << " != " << angleBetween(sh, th);
  }
  // The shortest rotation turns about an axis perpendicular to s and t.
  if (!(std::abs(glm::dot(quatVector(q), sh)) <= std::max(tol, 1e-12))) {
    return ::testing::AssertionFailure() << "axis not perpendicular to s: " << str(q);
  }
  return ::testing::AssertionSuccess();
}

} // namespace

TEST(Quaternion, IdentityConjugateNormAddAgainstGlm) {
  const Quat i = quatIdentity();
  EXPECT_EQ(i.w, 1.0);
  EXPECT_EQ(i.x, 0.0);
  EXPECT_EQ(i.y, 0.0);
  EXPECT_EQ(i.z, 0.0);
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const Quat q = anyQuat(rng), r = anyQuat(rng);
    ASSERT_TRUE(near(quatConjugate(q), glm::conjugate(q), 0.0));
    ASSERT_NEAR(quatNorm(q), glm::dot(q, q), 1e-14);
    ASSERT_TRUE(near(quatAdd(q, r), q + r, 0.0));
    ASSERT_TRUE(near(quatMul(q, i), q, 0.0));
    ASSERT_TRUE(near(quatMul(i, q), q, 0.0));
    // q q* = (0, n(q))
    ASSERT_TRUE(near(quatMul(q, quatConjugate(q)), Quat(quatNorm(q), 0, 0, 0), 1e-14));
    const Vec3 v = rng.vec(3.0);
    const double w = rng.uniform(-1, 1);
    ASSERT_TRUE(near(quatFromVector(v, w), Quat(w, v.x, v.y, v.z), 0.0));
    ASSERT_TRUE(near(quatVector(quatFromVector(v, w)), v, 0.0));
  }
  EXPECT_EQ(quatFromVector(Vec3(1, 2, 3)).w, 0.0); // a point has w = 0
}

// The reference's product against GLM's operator* and vtkMath::MultiplyQuaternion.
TEST(Quaternion, MulMatchesGlmAndVtk) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const Quat q = anyQuat(rng), r = anyQuat(rng);
    const Quat qr = quatMul(q, r);
    ASSERT_TRUE(near(qr, q * r, 1e-13)) << "sample " << k;
    const auto vq = toVtkQuat(q), vr = toVtkQuat(r);
    double out[4];
    vtkMath::MultiplyQuaternion(vq.data(), vr.data(), out);
    ASSERT_TRUE(near(qr, fromVtkQuat(out), 1e-13)) << "sample " << k;
  }
  // By hand: i j = k, j i = -k (the cross term's order).
  const Quat qi(0, 1, 0, 0), qj(0, 0, 1, 0), qk(0, 0, 0, 1);
  EXPECT_TRUE(near(quatMul(qi, qj), qk, 0.0));
  EXPECT_TRUE(near(quatMul(qj, qi), Quat(0, 0, 0, -1), 0.0));
  EXPECT_TRUE(near(quatMul(qi, qi), Quat(-1, 0, 0, 0), 0.0));
}

TEST(Quaternion, FromAxisAngleMatchesGlmAndAngleRoundTrips) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const Vec3 axis = rng.unitVector();
    const double len = rng.uniform(0.01, 100.0); // non-unit axes are normalized
    const double a = rng.uniform(0.0, kPi);
    const Quat q = quatFromAxisAngle(axis * len, a);
    ASSERT_TRUE(near(q, glm::angleAxis(a, axis), 1e-14)) << "sample " << k;
    ASSERT_TRUE(isUnit(q, 1e-14));
    ASSERT_NEAR(quatAngle(q), a, 1e-12);
    ASSERT_NEAR(quatAngle(Quat(-q.w, -q.x, -q.y, -q.z)), a, 1e-12); // -q: same rotation
    // Beyond pi the same rotation is the shorter one the other way.
    ASSERT_NEAR(quatAngle(quatFromAxisAngle(axis, 2.0 * kPi - a)), a, 1e-12);
  }
  EXPECT_TRUE(near(quatFromAxisAngle(Vec3(0.0), 1.0), quatIdentity(), 0.0));
  EXPECT_EQ(quatAngle(quatIdentity()), 0.0);
  EXPECT_NEAR(quatAngle(Quat(0, 1, 0, 0)), kPi, 1e-15);
}

// (9.2): q p q* against GLM's q * p, and the rotation matrix (9.3) times p.
TEST(Quaternion, RotateMatchesGlmAndMatrixAndPreservesLength) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const Quat q = rng.unitQuat();
    const Vec3 p = rng.vec(10.0);
    const Vec3 rp = rotate(q, p);
    ASSERT_TRUE(near(rp, glm::rotate(q, p), 1e-12)) << "sample " << k;
    ASSERT_TRUE(near(rp, quatToMatrix(q) * p, 1e-12)) << "sample " << k;
    ASSERT_NEAR(glm::length(rp), glm::length(p), 1e-12);
    ASSERT_TRUE(near(rotate(Quat(-q.w, -q.x, -q.y, -q.z), p), rp, 1e-12));
  }
  // By hand: a quarter turn about z takes x to y.
  const Quat qz = quatFromAxisAngle(Vec3(0, 0, 1), kPi / 2.0);
  EXPECT_TRUE(near(rotate(qz, Vec3(1, 0, 0)), Vec3(0, 1, 0), 1e-15));
  EXPECT_TRUE(near(rotate(qz, Vec3(0, 0, 2)), Vec3(0, 0, 2), 1e-15));
}

// (9.3) against glm::mat3_cast and vtkMath::QuaternionToMatrix3x3 ([w,x,y,z]).
TEST(Quaternion, ToMatrixMatchesGlmAndVtk) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const Quat q = rng.unitQuat();
    const Mat3 m = quatToMatrix(q);
    ASSERT_TRUE(near(m, glm::mat3_cast(q), 1e-14)) << "sample " << k;
    const auto vq = toVtkQuat(q);
    double a[3][3];
    vtkMath::QuaternionToMatrix3x3(vq.data(), a);
    Mat3 fromVtkMat;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        fromVtkMat[c][r] = a[r][c]; // VTK A[row][col], GLM m[col][row]
      }
    }
    ASSERT_TRUE(near(m, fromVtkMat, 1e-14)) << "sample " << k;
    ASSERT_TRUE(isOrthonormal(m, 1e-13));
    ASSERT_NEAR(glm::determinant(m), 1.0, 1e-13); // a rotation, not a reflection
    // q and -q are the same rotation: identical matrix.
    ASSERT_TRUE(near(quatToMatrix(Quat(-q.w, -q.x, -q.y, -q.z)), m, 0.0));
  }
  // (9.3) entry by entry for one quaternion, written as the reference writes it.
  const double x = 0.1, y = -0.3, z = 0.5, w = std::sqrt(1.0 - 0.35);
  const Mat3 m = quatToMatrix(Quat(w, x, y, z));
  EXPECT_DOUBLE_EQ(m[1][0], 2 * (x * y - w * z)); // row 0, col 1
  EXPECT_DOUBLE_EQ(m[2][0], 2 * (x * z + w * y));
  EXPECT_DOUBLE_EQ(m[0][1], 2 * (x * y + w * z));
  EXPECT_DOUBLE_EQ(m[2][1], 2 * (y * z - w * x));
  EXPECT_DOUBLE_EQ(m[0][2], 2 * (x * z - w * y));
  EXPECT_DOUBLE_EQ(m[1][2], 2 * (y * z + w * x));
  EXPECT_DOUBLE_EQ(m[0][0], 1 - 2 * (y * y + z * z));
  EXPECT_DOUBLE_EQ(m[1][1], 1 - 2 * (x * x + z * z));
  EXPECT_DOUBLE_EQ(m[2][2], 1 - 2 * (x * x + y * y));
}

// The matrices of 9.1 and (9.3) describe the same rotations; products match.
TEST(Quaternion, MatrixAgreesWithAxisRotationsAndProducts) {
  Rng rng;
  const Vec3 axes[3] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  for (int k = 0; k < kSamples; ++k) {
    const double phi = rng.uniform(-kPi, kPi);
    ASSERT_TRUE(
        near(quatToMatrix(quatFromAxisAngle(axes[0], phi)), linearPart(rotationX(phi)), 1e-14));
    ASSERT_TRUE(
        near(quatToMatrix(quatFromAxisAngle(axes[1], phi)), linearPart(rotationY(phi)), 1e-14));
    ASSERT_TRUE(
        near(quatToMatrix(quatFromAxisAngle(axes[2], phi)), linearPart(rotationZ(phi)), 1e-14));
    const Quat q = rng.unitQuat(), r = rng.unitQuat();
    ASSERT_TRUE(near(quatToMatrix(quatMul(q, r)), quatToMatrix(q) * quatToMatrix(r), 1e-13));
    // q r applies r first: rotate(q r, p) = rotate(q, rotate(r, p)).
    const Vec3 p = rng.vec(5.0);
    ASSERT_TRUE(near(rotate(quatMul(q, r), p), rotate(q, rotate(r, p)), 1e-12));
  }
}

// (9.4) over random directions of random lengths; also against glm::rotation.
TEST(Quaternion, RotationBetweenRandomDirections) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const Vec3 s = rng.unitVector(), t = rng.unitVector();
    const double ls = rng.uniform(1e-3, 1e3), lt = rng.uniform(1e-3, 1e3);
    ASSERT_TRUE(rotatesOnto(s * ls, t * lt, 1e-9)) << "sample " << k;
    const Quat q = rotationBetween(s * ls, t * lt);
    // Non-unit inputs give the rotation of the unit ones.
    ASSERT_TRUE(near(q, rotationBetween(s, t), 1e-13));
    // The angle is acos(s . t) (acos is accurate away from the poles).
    const double c = glm::dot(s, t);
    if (std::abs(c) < 0.99) {
      ASSERT_NEAR(quatAngle(q), std::acos(c), 1e-12);
      ASSERT_TRUE(near(q, glm::rotation(s, t), 1e-12));
      // (9.4) written out: ((s x t) / sqrt(2(1 + s.t)), sqrt(2(1 + s.t)) / 2).
      const double d = std::sqrt(2.0 * (1.0 + c));
      const Vec3 v = glm::cross(s, t) / d;
      ASSERT_TRUE(near(q, Quat(d / 2.0, v.x, v.y, v.z), 1e-12));
    }
  }
}

TEST(Quaternion, RotationBetweenEqualDirectionsIsIdentity) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const Vec3 s = rng.unitVector();
    ASSERT_TRUE(near(rotationBetween(s, s), quatIdentity(), 1e-15));
    ASSERT_TRUE(near(rotationBetween(s * 3.0, s * 0.25), quatIdentity(), 1e-15));
    ASSERT_TRUE(rotatesOnto(s, s, 1e-15));
  }
}

// s = -t: the reference divides by zero; any half turn about an axis
// perpendicular to s is right.
TEST(Quaternion, RotationBetweenOppositeDirections) {
  Rng rng;
  const Vec3 axes[] = {Vec3(1, 0, 0),
                       Vec3(0, 1, 0),
                       Vec3(0, 0, 1),
                       Vec3(-1, 0, 0),
                       Vec3(0, -1, 0),
                       Vec3(0, 0, -1),
                       glm::normalize(Vec3(1, 1, 1))};
  for (const Vec3& s : axes) {
    ASSERT_TRUE(rotatesOnto(s, -s, 1e-15)) << str(s);
    ASSERT_NEAR(quatAngle(rotationBetween(s, -s)), kPi, 1e-15);
  }
  for (int k = 0; k < kSamples; ++k) {
    const Vec3 s = rng.unitVector();
    ASSERT_TRUE(rotatesOnto(s, -s, 1e-12)) << "sample " << k;
    ASSERT_TRUE(rotatesOnto(s * 7.0, -s * 0.5, 1e-12)) << "sample " << k;
    ASSERT_NEAR(quatAngle(rotationBetween(s, -s)), kPi, 1e-12);
  }
}

// s within 1e-7 of -t: (9.4)'s 1 + s.t cancels catastrophically here; the
// result must still rotate s onto t.
TEST(Quaternion, RotationBetweenNearlyOppositeDirections) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const Vec3 s = rng.unitVector();
    const Vec3 perp = glm::normalize(glm::cross(s, rng.unitVector()));
    for (double eps : {1e-5, 1e-6, 1e-7, 3e-8, 1e-8, 3e-9, 1e-10}) {
      const Vec3 t = glm::normalize(-s + eps * perp);
      ASSERT_TRUE(rotatesOnto(s, t, 1e-6)) << "sample " << k << " eps " << eps;
      ASSERT_NEAR(quatAngle(rotationBetween(s, t)), kPi - eps, 1e-6);
    }
    // The case of the issue: 1e-7 off -s, in a random direction, and at 1e-9.
    const Vec3 t7 = -s + 1e-7 * rng.unitVector();
    ASSERT_TRUE(rotatesOnto(s, t7, 1e-6)) << "sample " << k;
    ASSERT_NEAR(quatAngle(rotationBetween(s, t7)),
                std::acos(std::max(-1.0, glm::dot(s, glm::normalize(t7)))), 1e-6);
  }
}

// No direction, no rotation: a zero (or non-finite) vector gives the identity.
TEST(Quaternion, RotationBetweenDegenerateInputsGivesIdentity) {
  const Vec3 zero(0.0), e(0.0, 0.0, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(near(rotationBetween(zero, e), quatIdentity(), 0.0));
  EXPECT_TRUE(near(rotationBetween(e, zero), quatIdentity(), 0.0));
  EXPECT_TRUE(near(rotationBetween(zero, zero), quatIdentity(), 0.0));
  for (const Vec3& bad : {Vec3(nan, 0, 0), Vec3(inf, 1, 0), Vec3(1e-320, 0, 0)}) {
    const Quat q = rotationBetween(bad, e);
    EXPECT_TRUE(finite(q)) << str(q);
    EXPECT_TRUE(isUnit(q, 1e-12));
    const Quat r = rotationBetween(e, bad);
    EXPECT_TRUE(finite(r)) << str(r);
    EXPECT_TRUE(isUnit(r, 1e-12));
  }
  // Tiny but normal lengths are still directions.
  EXPECT_TRUE(rotatesOnto(Vec3(1e-150, 0, 0), Vec3(0, 1e-150, 0), 1e-12));
  EXPECT_TRUE(rotatesOnto(Vec3(1e150, 0, 0), Vec3(0, 0, 1e150), 1e-12));
}

TEST(Quaternion, RenormalizeBasics) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const Quat q = rng.unitQuat();
    const double scale = rng.uniform(1e-3, 1e3);
    const Quat scaled(q.w * scale, q.x * scale, q.y * scale, q.z * scale);
    ASSERT_TRUE(near(renormalize(scaled), q, 1e-15));
    ASSERT_TRUE(near(renormalize(scaled), glm::normalize(scaled), 1e-15));
  }
  EXPECT_TRUE(near(renormalize(Quat(0, 0, 0, 0)), quatIdentity(), 0.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(near(renormalize(Quat(nan, 0, 0, 0)), quatIdentity(), 0.0));
}

// 10^6 products with random unit increments, renormalized each step, stay unit.
TEST(Quaternion, RenormalizeKeepsUnitOverAMillionSteps) {
  Rng rng;
  Quat q = rng.unitQuat();
  Quat reference = q; // the same walk in GLM, for the end result
  double worst = 0.0;
  for (int k = 0; k < 1000000; ++k) {
    const Quat inc = rng.smallRotation(0.1);
    q = renormalize(quatMul(q, inc));
    reference = glm::normalize(reference * inc);
    worst = std::max(worst, std::abs(length(q) - 1.0));
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_TRUE(finite(q));
  // Same walk, same place (rounding differs only in the last bits per step).
  EXPECT_LE(rotationDistance(q, reference), 1e-6);
}

TEST(Quaternion, CanonicalAndRotationDistance) {
  Rng rng;
  for (int k = 0; k < kSamples; ++k) {
    const Quat q = rng.unitQuat();
    const Quat c = canonical(q);
    ASSERT_GE(c.w, 0.0);
    ASSERT_TRUE(nearUpToSign(c, q, 0.0));
    ASSERT_TRUE(near(canonical(Quat(-q.w, -q.x, -q.y, -q.z)), c, 0.0));
    ASSERT_LE(rotationDistance(q, Quat(-q.w, -q.x, -q.y, -q.z)), 1e-7);
    // Moving q by a known angle about any axis is that far away.
    const double a = rng.uniform(0.0, kPi);
    const Quat moved = q * glm::angleAxis(a, rng.unitVector());
    ASSERT_NEAR(rotationDistance(q, moved), a, 1e-9);
    ASSERT_NEAR(rotationDistance(moved, q), a, 1e-9);
    const Quat r = rng.unitQuat();
    ASSERT_NEAR(rotationDistance(q, r), glm::angle(canonical(glm::inverse(q) * r)), 1e-6);
  }
}
