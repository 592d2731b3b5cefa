// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Quaternion curves for key frame animation (reference section 9.2, Shoemake
// [5]): slerp, squad, and squad's control points for non-uniform key times.
// All inputs are unit quaternions.
#include "math/MathTypes.h"

#include <optional>

namespace qv {

double quatDot(const Quat& a, const Quat& b);

// log q = a u for q = (sin(a) u, cos(a)), a in [0, pi]; the identity gives 0.
// q = -1 has no axis and also gives 0.
Vec3 quatLog(const Quat& q);
// exp(v) = (sin|v| v/|v|, cos|v|), the inverse of quatLog.
Quat quatExp(const Vec3& v);

// Shoemake's slerp [5]: the great arc from q0 to q1 as given (through the
// 4D sphere, so q1 = -q0 turns a full 2 pi), at constant angular speed.
// Written q0 exp(u log(q0^-1 q1)), which stays exact for tiny angles.
Quat slerp(const Quat& q0, const Quat& q1, double u);
// The rotation the short way: q1 is negated first when q0 . q1 < 0 (q1 and
// -q1 are one rotation), so q1 = -q0 gives no motion at all.
Quat slerpShortest(const Quat& q0, const Quat& q1, double u);

// Shoemake's squad [5]: slerp(slerp(q0, q1, u), slerp(a, b, u), 2u(1 - u)),
// with a the outgoing control at q0 and b the incoming control at q1.
Quat squad(const Quat& q0, const Quat& a, const Quat& b, const Quat& q1, double u);

// The log of the rotation q^-1 r taken the short way (|result| <= pi/2), so
// the sign of either quaternion does not matter.
Vec3 relativeLog(const Quat& q, const Quat& r);

// Shoemake's control point for uniformly spaced keys [5]:
//   s_i = q_i exp(-(log(q_i^-1 q_{i+1}) + log(q_i^-1 q_{i-1})) / 4).
Quat squadControl(const Quat& prev, const Quat& q, const Quat& next);

// The tangent of a C1 curve at a key q, in q's frame: dq/dt = q (v, 0), so the
// body angular velocity is 2v. A neighbour counts when present and its
// segment duration h is positive. Both: the Catmull-Rom / Kochanek-Bartels
// tangent for non-uniform times, (log(q^-1 next) - log(q^-1 prev)) / (hPrev + hNext);
// one: the one-sided difference; none: 0.
Vec3 keyTangent(const Quat& q, const std::optional<Quat>& prev, double hPrev,
                const std::optional<Quat>& next, double hNext);

// Squad's controls for the segment q0 -> q1 of duration h with key tangents
// v0, v1 (keyTangent). They are chosen so the segment's time derivative is
// q0 v0 at its start and q1 v1 at its end, so neighbouring segments that share
// a key tangent meet C1 whatever their durations. q1 must be on q0's side
// (q0 . q1 >= 0). For uniform keys they are squadControl's s_i.
Quat squadOutgoingControl(const Quat& q0, const Quat& q1, const Vec3& v0, double h);
Quat squadIncomingControl(const Quat& q0, const Quat& q1, const Vec3& v1, double h);

} // namespace qv
