// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Affine transforms of reference section 9.1. Free functions on GLM types;
// matrices act on column vectors, so X = T * R applies R first.
#include "math/MathTypes.h"

#include <array>
#include <optional>
#include <string_view>

namespace qv {

Mat4 translation(const Vec3& t);
Mat4 rotationX(double phi); // R_x(phi) of 9.1
Mat4 rotationY(double phi); // R_y(phi) of 9.1
Mat4 rotationZ(double phi); // R_z(phi) of 9.1
Mat4 scaling(const Vec3& s);

// A shear sets one off-diagonal entry of A (9.1). The pair names the axis that
// moves and the axis it moves in proportion to: XY means x' = x + k*y (a_01).
enum class ShearPair { XY, XZ, YX, YZ, ZX, ZY };
constexpr std::array<ShearPair, 6> kAllShearPairs = {ShearPair::XY, ShearPair::XZ, ShearPair::YX,
                                                     ShearPair::YZ, ShearPair::ZX, ShearPair::ZY};
Mat4 shearing(ShearPair pair, double k);
std::string_view shearPairName(ShearPair pair);
std::optional<ShearPair> shearPairFromName(std::string_view name);
int shearRow(ShearPair pair);    // the axis that moves (0..2)
int shearColumn(ShearPair pair); // the axis it moves with (0..2)

// X = outer * inner: inner is applied first, written last (9.1).
Mat4 compose(const Mat4& outer, const Mat4& inner);

Mat3 linearPart(const Mat4& x);      // A
Vec3 translationPart(const Mat4& x); // t
Mat4 affine(const Mat3& a, const Vec3& t);

// True when the bottom row is (0, 0, 0, 1).
bool isAffine(const Mat4& x, double tol = 1e-12);
// True when A^T A = I within tol (rotations and reflections). Scaled or sheared
// matrices fail, so callers can never apply (9.1) to them by mistake.
bool isOrthonormal(const Mat3& a, double tol = 1e-9);

// The general inverse (any invertible 4x4).
Mat4 inverseGeneral(const Mat4& x);
// (9.1): A^T with -(t . column) as translation. Only defined for affine X with
// orthonormal A; returns nothing otherwise.
std::optional<Mat4> inverseOrthonormal(const Mat4& x, double tol = 1e-9);
// The cheap path when it applies, the general inverse otherwise.
Mat4 inverseAffine(const Mat4& x);

Vec3 transformPoint(const Mat4& x, const Vec3& p);
Vec3 transformVector(const Mat4& x, const Vec3& v);

// Row-major 16 numbers, the order people (and our JSON files) write matrices in.
std::array<double, 16> toRowMajor(const Mat4& x);
Mat4 fromRowMajor(const std::array<double, 16>& rows);

double maxAbsDifference(const Mat4& a, const Mat4& b);

} // namespace qv
