// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Quaternion algebra of reference section 9.1, written out from the reference's
// (q_v, q_w) formulas rather than delegated to GLM, so tests can check one
// against the other.
#include "math/MathTypes.h"

namespace qv {

Quat quatIdentity();                                    // i = (0, 1)
Quat quatMul(const Quat& q, const Quat& r);             // q r
Quat quatAdd(const Quat& q, const Quat& r);             // q + r
Quat quatConjugate(const Quat& q);                      // q* = (-q_v, q_w)
double quatNorm(const Quat& q);                         // n(q) = q_x^2 + q_y^2 + q_z^2 + q_w^2
Quat quatFromVector(const Vec3& v, double w = 0.0);     // p as a quaternion
Vec3 quatVector(const Quat& q);                         // q_v
Quat quatFromAxisAngle(const Vec3& axis, double angle); // (sin(a/2) u, cos(a/2))
double quatAngle(const Quat& q);                        // rotation angle in [0, pi]

// (9.2): q p q* for a unit quaternion q; p is a point or a vector.
Vec3 rotate(const Quat& q, const Vec3& p);

// (9.3): unit quaternion to a 3x3 rotation matrix.
Mat3 quatToMatrix(const Quat& q);

// (9.4): the shortest rotation taking direction s onto direction t. Inputs
// need not be unit length; a zero vector gives the identity (no direction).
Quat rotationBetween(const Vec3& s, const Vec3& t);

// Back onto the unit sphere; a zero quaternion becomes the identity.
Quat renormalize(const Quat& q);

// The same rotation with q_w >= 0 (q and -q are one rotation).
Quat canonical(const Quat& q);

// Angle of the rotation a^-1 b, i.e. how far apart two rotations are.
double rotationDistance(const Quat& a, const Quat& b);

} // namespace qv
