// SPDX-License-Identifier: BSD-3-Clause
// Tests of the affine transforms of reference section 9.1 (data/math/Transforms.h),
// each checked against GLM's and VTK's own implementations over seeded random
// inputs, plus the properties the reference states.
#include "MathTestUtil.h"
#include "math/Transforms.h"

#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkTransform.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/transform2.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <gtest/gtest.h>
#include <limits>
#include <set>
#include <string>

using namespace qv;
using namespace qvtest;

namespace {

Mat4 vtkMatrixOf(vtkTransform* t) {
  return fromVtk(t->GetMatrix());
}

// The coordinate axes, and rotation about one of them by qv, by VTK (degrees)
// and, in the tests, by GLM (radians, axis vector).
const Vec3 kAxes[3] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};

Mat4 qvRotation(int axis, double phi) {
  return axis == 0 ? rotationX(phi) : axis == 1 ? rotationY(phi) : rotationZ(phi);
}

void vtkRotate(vtkTransform* t, int axis, double deg) {
  if (axis == 0) {
    t->RotateX(deg);
  } else if (axis == 1) {
    t->RotateY(deg);
  } else {
    t->RotateZ(deg);
  }
}

// A random invertible, well-conditioned affine matrix: rotation * scale *
// shear * rotation with a translation, all built with GLM.
Mat4 randomAffine(Rng& rng) {
  Mat3 shear(1.0);
  shear[rng.integer(0, 2)][rng.integer(0, 2)] += rng.uniform(-0.5, 0.5);
  const Mat3 a = glm::mat3_cast(rng.unitQuat()) *
                 Mat3(glm::scale(Mat4(1.0), Vec3(rng.uniform(0.5, 2.0), rng.uniform(0.5, 2.0),
                                                 rng.uniform(0.5, 2.0)))) *
                 shear * glm::mat3_cast(rng.unitQuat());
  Mat4 m(a);
  m[3] = glm::dvec4(rng.vec(10.0), 1.0);
  return m;
}

} // namespace

// 9.1: translation puts t in the last column (t_x, t_y, t_z).
TEST(Transforms, TranslationMatchesGlmAndVtk) {
  Rng rng;
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 t = rng.vec(100.0);
    const Mat4 m = translation(t);
    ASSERT_TRUE(near(m, glm::translate(Mat4(1.0), t), 0.0)) << "sample " << i;
    vtkNew<vtkTransform> vt;
    vt->Translate(t.x, t.y, t.z);
    ASSERT_TRUE(near(m, vtkMatrixOf(vt), 0.0)) << "sample " << i;
    ASSERT_EQ(m[3][0], t.x); // row 0, column 3 (GLM is m[col][row])
    ASSERT_EQ(m[3][1], t.y);
    ASSERT_EQ(m[3][2], t.z);
  }
}

// 9.1: R_x, R_y, R_z against glm::rotate (radians) and vtkTransform (degrees).
TEST(Transforms, AxisRotationsMatchGlmAndVtk) {
  Rng rng;
  for (int i = 0; i < kSamples; ++i) {
    const double phi = rng.uniform(-2.0 * kPi, 2.0 * kPi);
    for (int axis = 0; axis < 3; ++axis) {
      const Mat4 m = qvRotation(axis, phi);
      ASSERT_TRUE(near(m, glm::rotate(Mat4(1.0), phi, kAxes[axis]), 1e-14))
          << "axis " << axis << " phi " << phi;
      vtkNew<vtkTransform> vt;
      vtkRotate(vt, axis, degrees(phi));
      ASSERT_TRUE(near(m, vtkMatrixOf(vt), 1e-12)) << "axis " << axis << " phi " << phi;
      ASSERT_TRUE(isOrthonormal(linearPart(m)));
    }
  }
}

// 9.1 by hand: positive angles turn counter-clockwise (right-handed).
TEST(Transforms, AxisRotationsQuarterTurnsByHand) {
  const double h = kPi / 2.0;
  EXPECT_TRUE(near(transformPoint(rotationX(h), Vec3(0, 1, 0)), Vec3(0, 0, 1), 1e-15));
  EXPECT_TRUE(near(transformPoint(rotationY(h), Vec3(0, 0, 1)), Vec3(1, 0, 0), 1e-15));
  EXPECT_TRUE(near(transformPoint(rotationZ(h), Vec3(1, 0, 0)), Vec3(0, 1, 0), 1e-15));
  // R_z: row 0 is (cos, -sin, 0, 0).
  const Mat4 rz = rotationZ(0.3);
  EXPECT_DOUBLE_EQ(rz[0][0], std::cos(0.3));
  EXPECT_DOUBLE_EQ(rz[1][0], -std::sin(0.3));
  EXPECT_DOUBLE_EQ(rz[0][1], std::sin(0.3));
}

TEST(Transforms, ScalingMatchesGlmAndVtk) {
  Rng rng;
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 s = rng.vec(10.0);
    const Mat4 m = scaling(s);
    ASSERT_TRUE(near(m, glm::scale(Mat4(1.0), s), 0.0)) << "sample " << i;
    vtkNew<vtkTransform> vt;
    vt->Scale(s.x, s.y, s.z);
    ASSERT_TRUE(near(m, vtkMatrixOf(vt), 0.0)) << "sample " << i;
  }
}

// 9.1: X = T R applies R first. vtkTransform in PreMultiply mode (its default)
// right-multiplies each new operation, so Translate-then-Rotate builds T R;
// in PostMultiply mode Rotate-then-Translate builds the same matrix.
TEST(Transforms, ComposeAppliesInnerFirst) {
  Rng rng;
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 t = rng.vec(10.0);
    const int axis = rng.integer(0, 2);
    const double phi = rng.uniform(-kPi, kPi);
    const Mat4 tr = compose(translation(t), qvRotation(axis, phi));

    ASSERT_TRUE(
        near(tr, glm::translate(Mat4(1.0), t) * glm::rotate(Mat4(1.0), phi, kAxes[axis]), 1e-13));

    vtkNew<vtkTransform> pre; // PreMultiply: M = M * op
    pre->Translate(t.x, t.y, t.z);
    vtkRotate(pre, axis, degrees(phi));
    ASSERT_TRUE(near(tr, vtkMatrixOf(pre), 1e-12));

    vtkNew<vtkTransform> post; // PostMultiply: M = op * M
    post->PostMultiply();
    vtkRotate(post, axis, degrees(phi));
    post->Translate(t.x, t.y, t.z);
    ASSERT_TRUE(near(tr, vtkMatrixOf(post), 1e-12));

    // Concatenate follows the same rule: PreMultiply appends on the right.
    const Mat4 a = randomAffine(rng), b = randomAffine(rng);
    vtkNew<vtkMatrix4x4> va, vb;
    toVtk(a, va);
    toVtk(b, vb);
    vtkNew<vtkTransform> cat;
    cat->Concatenate(va);
    cat->Concatenate(vb);
    ASSERT_LE(maxAbs(compose(a, b), vtkMatrixOf(cat)), 1e-12 * (1.0 + maxAbs(a * b, Mat4(0.0))));

    // On a point: R first, then T; not T first.
    const Vec3 p = rng.vec(5.0);
    double rotated[3];
    vtkNew<vtkTransform> onlyR;
    vtkRotate(onlyR, axis, degrees(phi));
    const double pin[3] = {p.x, p.y, p.z};
    onlyR->TransformPoint(pin, rotated);
    const Vec3 expected = Vec3(rotated[0], rotated[1], rotated[2]) + t;
    ASSERT_TRUE(near(transformPoint(tr, p), expected, 1e-12)) << "sample " << i;
  }
}

// 9.1: "The order in which the matrices are multiplied has influence".
TEST(Transforms, CompositionOrderMatters) {
  Rng rng;
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 t = rng.unitVector() * rng.uniform(1.0, 10.0);
    const int axis = rng.integer(0, 2);
    // Keep t off the rotation axis and the angle away from 0 and 2 pi, so that
    // T R and R T really differ: their translations are t and R t.
    Vec3 tOff = t;
    tOff[axis] = 0.0;
    if (glm::length(tOff) < 0.5) {
      continue;
    }
    const Mat4 r = qvRotation(axis, rng.uniform(0.5, 2.0 * kPi - 0.5));
    const Mat4 tm = translation(tOff);
    const Mat4 tr = compose(tm, r), rt = compose(r, tm);
    ASSERT_GT(maxAbsDifference(tr, rt), 0.1) << "sample " << i;
    // Same linear part; the translations are t and R t.
    ASSERT_TRUE(near(linearPart(tr), linearPart(rt), 1e-15));
    ASSERT_TRUE(near(translationPart(tr), tOff, 1e-15));
    ASSERT_TRUE(near(translationPart(rt), transformVector(r, tOff), 1e-12));
  }
}

// 9.1: a shear sets exactly one off-diagonal entry a_{row,col} of A.
TEST(Transforms, ShearingSetsExactlyOneEntryForAllSixPairs) {
  struct Expect {
    ShearPair pair;
    int row, col; // row moves in proportion to col
  };
  const Expect table[] = {{ShearPair::XY, 0, 1}, {ShearPair::XZ, 0, 2}, {ShearPair::YX, 1, 0},
                          {ShearPair::YZ, 1, 2}, {ShearPair::ZX, 2, 0}, {ShearPair::ZY, 2, 1}};
  Rng rng;
  for (const Expect& e : table) {
    SCOPED_TRACE(std::string(shearPairName(e.pair)));
    EXPECT_EQ(shearRow(e.pair), e.row);
    EXPECT_EQ(shearColumn(e.pair), e.col);
    for (int i = 0; i < 200; ++i) {
      const double k = rng.uniform(-5.0, 5.0);
      const Mat4 m = shearing(e.pair, k);
      for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
          const double expected = (r == e.row && c == e.col) ? k : (r == c ? 1.0 : 0.0);
          ASSERT_EQ(m[c][r], expected) << "row " << r << " col " << c; // m[col][row]
        }
      }
      // On a point: coordinate `row` moves by k * coordinate `col`, no other.
      const Vec3 p = rng.vec(10.0);
      Vec3 expected = p;
      expected[e.row] += k * p[e.col];
      ASSERT_TRUE(near(transformPoint(m, p), expected, 1e-13));
      ASSERT_FALSE(isOrthonormal(linearPart(m)));
    }
  }
  // The named example of the header: XY means x' = x + k*y.
  EXPECT_TRUE(
      near(transformPoint(shearing(ShearPair::XY, 2.0), Vec3(1, 3, 5)), Vec3(7, 3, 5), 0.0));
  // And GLM's own shears (gtx/transform2): shearX3D(s, t) moves y and z with x.
  EXPECT_TRUE(near(shearing(ShearPair::YX, 0.7), glm::shearX3D(Mat4(1.0), 0.7, 0.0), 0.0));
  EXPECT_TRUE(near(shearing(ShearPair::ZX, 0.7), glm::shearX3D(Mat4(1.0), 0.0, 0.7), 0.0));
  EXPECT_TRUE(near(shearing(ShearPair::XY, 0.7), glm::shearY3D(Mat4(1.0), 0.7, 0.0), 0.0));
  EXPECT_TRUE(near(shearing(ShearPair::ZY, 0.7), glm::shearY3D(Mat4(1.0), 0.0, 0.7), 0.0));
  EXPECT_TRUE(near(shearing(ShearPair::XZ, 0.7), glm::shearZ3D(Mat4(1.0), 0.7, 0.0), 0.0));
  EXPECT_TRUE(near(shearing(ShearPair::YZ, 0.7), glm::shearZ3D(Mat4(1.0), 0.0, 0.7), 0.0));
}

TEST(Transforms, ShearPairNamesRoundTrip) {
  std::set<std::string> names;
  for (ShearPair p : kAllShearPairs) {
    const std::string_view name = shearPairName(p);
    EXPECT_EQ(name.size(), 2u);
    names.insert(std::string(name));
    const auto back = shearPairFromName(name);
    ASSERT_TRUE(back.has_value()) << name;
    EXPECT_EQ(*back, p) << name;
  }
  EXPECT_EQ(names.size(), 6u); // all distinct
  EXPECT_EQ(shearPairName(ShearPair::XY), "xy");
  EXPECT_EQ(shearPairName(ShearPair::ZX), "zx");
  EXPECT_EQ(shearPairFromName("yz"), ShearPair::YZ);
  EXPECT_FALSE(shearPairFromName("").has_value());
  EXPECT_FALSE(shearPairFromName("xx").has_value());
  EXPECT_FALSE(shearPairFromName("xyz").has_value());
  EXPECT_FALSE(shearPairFromName("shear").has_value());
}

// Row-major is the order vtkMatrix4x4 stores (DeepCopy of 16 doubles).
TEST(Transforms, RowMajorRoundTripAndVtkOrder) {
  Rng rng;
  for (int i = 0; i < kSamples; ++i) {
    Mat4 m;
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        m[c][r] = rng.uniform(-100.0, 100.0);
      }
    }
    const std::array<double, 16> rows = toRowMajor(m);
    ASSERT_TRUE(near(fromRowMajor(rows), m, 0.0));
    vtkNew<vtkMatrix4x4> vm;
    vm->DeepCopy(rows.data());
    ASSERT_TRUE(near(fromVtk(vm), m, 0.0)) << "sample " << i;
    ASSERT_EQ(toRowMajor(fromRowMajor(rows)), rows);
  }
  const auto rows = toRowMajor(translation(Vec3(1, 2, 3)));
  EXPECT_EQ(rows[3], 1.0);
  EXPECT_EQ(rows[7], 2.0);
  EXPECT_EQ(rows[11], 3.0);
  EXPECT_EQ(rows[15], 1.0);
  EXPECT_EQ(rows[12], 0.0);
}

TEST(Transforms, PartsAndAffineRoundTrip) {
  Rng rng;
  for (int i = 0; i < kSamples; ++i) {
    const Mat4 x = randomAffine(rng);
    ASSERT_TRUE(near(affine(linearPart(x), translationPart(x)), x, 0.0));
    ASSERT_TRUE(isAffine(x));
    const Vec3 t = rng.vec(10.0);
    ASSERT_TRUE(near(translationPart(translation(t)), t, 0.0));
    ASSERT_TRUE(near(linearPart(translation(t)), Mat3(1.0), 0.0));
  }
  Mat4 projective(1.0);
  projective[2][3] = -1.0; // row 3, column 2: a perspective divide
  EXPECT_FALSE(isAffine(projective));
  Mat4 w(1.0);
  w[3][3] = 2.0;
  EXPECT_FALSE(isAffine(w));
}

TEST(Transforms, IsOrthonormalAcceptsRotationsAndReflectionsOnly) {
  Rng rng;
  for (int i = 0; i < kSamples; ++i) {
    const Mat3 r = glm::mat3_cast(rng.unitQuat());
    ASSERT_TRUE(isOrthonormal(r));
    ASSERT_TRUE(isOrthonormal(r * Mat3(scaling(Vec3(-1, 1, 1))))); // reflection
    const double s = rng.uniform(1.01, 3.0);
    ASSERT_FALSE(isOrthonormal(r * s));
    ASSERT_FALSE(isOrthonormal(r * Mat3(scaling(Vec3(1, 1, 1.0 / s)))));
    const ShearPair p = kAllShearPairs[static_cast<std::size_t>(rng.integer(0, 5))];
    ASSERT_FALSE(isOrthonormal(r * linearPart(shearing(p, rng.uniform(0.01, 2.0)))));
  }
  Mat3 nan(1.0);
  nan[1][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(isOrthonormal(nan));
  // Unit columns are not enough: they must also be orthogonal (a sheared
  // frame with normalized axes).
  Mat3 skew(1.0);
  skew[1] = glm::normalize(Vec3(1.0, 1.0, 0.0));
  EXPECT_FALSE(isOrthonormal(skew));
  EXPECT_FALSE(inverseOrthonormal(Mat4(skew)).has_value());
  for (int i = 0; i < kSamples; ++i) {
    const Mat3 r = glm::mat3_cast(rng.unitQuat());
    Mat3 a = r;
    a[2] = glm::normalize(r[2] + rng.uniform(0.01, 1.0) * r[0]); // still unit length
    ASSERT_FALSE(isOrthonormal(a)) << "sample " << i;
    ASSERT_FALSE(inverseOrthonormal(affine(a, rng.vec(10.0))).has_value()) << "sample " << i;
  }
}

// The general inverse against vtkMatrix4x4::Invert and glm::inverse.
TEST(Transforms, InverseGeneralMatchesVtkAndGlm) {
  Rng rng;
  for (int i = 0; i < kSamples; ++i) {
    const Mat4 x = randomAffine(rng);
    vtkNew<vtkMatrix4x4> vx, vinv;
    toVtk(x, vx);
    vtkMatrix4x4::Invert(vx, vinv);
    const Mat4 inv = inverseGeneral(x);
    ASSERT_TRUE(near(inv, fromVtk(vinv), 1e-10)) << "sample " << i;
    ASSERT_TRUE(near(inv, glm::inverse(x), 1e-10)) << "sample " << i;
    ASSERT_TRUE(near(inv * x, Mat4(1.0), 1e-10)) << "sample " << i;
    // inverseAffine falls back to the general inverse for non-rigid X.
    ASSERT_TRUE(near(inverseAffine(x), inv, 0.0));
  }
}

// (9.1): for rigid X = T R the cheap inverse equals the general one.
TEST(Transforms, InverseOrthonormalEqualsGeneralForRigid) {
  Rng rng;
  for (int i = 0; i < kSamples; ++i) {
    const Mat4 x = rng.rigid(10.0);
    const auto fast = inverseOrthonormal(x);
    ASSERT_TRUE(fast.has_value()) << "sample " << i << str(x);
    vtkNew<vtkMatrix4x4> vx, vinv;
    toVtk(x, vx);
    vtkMatrix4x4::Invert(vx, vinv);
    ASSERT_TRUE(near(*fast, fromVtk(vinv), 1e-12)) << "sample " << i;
    ASSERT_TRUE(near(*fast, glm::inverse(x), 1e-12)) << "sample " << i;
    ASSERT_TRUE(near(*fast * x, Mat4(1.0), 1e-12)) << "sample " << i;
    ASSERT_TRUE(near(x * *fast, Mat4(1.0), 1e-12)) << "sample " << i;
    ASSERT_TRUE(near(inverseAffine(x), *fast, 0.0));
    // The translation of (9.1) is -(t . column_i) = -(A^T t)_i.
    const Mat3 a = linearPart(x);
    ASSERT_TRUE(near(translationPart(*fast), -(glm::transpose(a) * translationPart(x)), 1e-12));
    ASSERT_TRUE(near(linearPart(*fast), glm::transpose(a), 0.0));
  }
  // A pure translation by hand.
  const auto t = inverseOrthonormal(translation(Vec3(1, -2, 3)));
  ASSERT_TRUE(t.has_value());
  EXPECT_TRUE(near(*t, translation(Vec3(-1, 2, -3)), 0.0));
}

// (9.1) only holds for orthonormal A; scaled or sheared X must be refused.
TEST(Transforms, InverseOrthonormalRefusesScaledShearedAndProjective) {
  Rng rng;
  for (int i = 0; i < kSamples; ++i) {
    const Mat4 x = rng.rigid(10.0);
    const double s = rng.uniform(1.001, 3.0);
    const Mat4 scaled = compose(x, scaling(Vec3(1.0, s, 1.0)));
    EXPECT_FALSE(isOrthonormal(linearPart(scaled)));
    ASSERT_FALSE(inverseOrthonormal(scaled).has_value()) << "sample " << i;
    const ShearPair p = kAllShearPairs[static_cast<std::size_t>(i % 6)];
    const Mat4 sheared = compose(x, shearing(p, rng.uniform(0.01, 2.0)));
    EXPECT_FALSE(isOrthonormal(linearPart(sheared)));
    ASSERT_FALSE(inverseOrthonormal(sheared).has_value()) << "sample " << i;
    Mat4 projective = x;
    projective[0][3] = 0.5; // bottom row no longer (0, 0, 0, 1)
    ASSERT_FALSE(inverseOrthonormal(projective).has_value()) << "sample " << i;
  }
}

// Points get the translation, vectors do not; as vtkTransform does it.
TEST(Transforms, TransformPointAndVectorMatchVtk) {
  Rng rng;
  for (int i = 0; i < kSamples; ++i) {
    const Mat4 x = randomAffine(rng);
    vtkNew<vtkMatrix4x4> vx;
    toVtk(x, vx);
    vtkNew<vtkTransform> vt;
    vt->SetMatrix(vx);
    const Vec3 p = rng.vec(10.0);
    const double in[3] = {p.x, p.y, p.z};
    double outP[3], outV[3];
    vt->TransformPoint(in, outP);
    vt->TransformVector(in, outV);
    ASSERT_TRUE(near(transformPoint(x, p), Vec3(outP[0], outP[1], outP[2]), 1e-12));
    ASSERT_TRUE(near(transformVector(x, p), Vec3(outV[0], outV[1], outV[2]), 1e-12));
    ASSERT_TRUE(near(transformPoint(x, p) - transformVector(x, p), translationPart(x), 1e-12));
  }
}

TEST(Transforms, MaxAbsDifference) {
  Mat4 a(1.0), b(1.0);
  EXPECT_EQ(maxAbsDifference(a, b), 0.0);
  b[2][1] = -0.25;
  b[3][0] = 0.125;
  EXPECT_EQ(maxAbsDifference(a, b), 0.25);
  EXPECT_EQ(maxAbsDifference(b, a), 0.25);
}
