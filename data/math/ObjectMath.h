// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// View-space object control: reference section 9.3, equations (9.5) and (9.6).
// Pure functions; interactors/ObjectManipulator feeds them mouse gestures.
#include "math/MathTypes.h"

namespace qv {

// (9.6): X_view = T_view T_view,C M^(q*) T_view,-C. The object turns about its
// centre C_view by the inverse of the accumulated trackball rotation q (so it
// moves the way the camera would have made it appear to move), then moves by
// the view-space translation t (pan and zoom).
Mat4 objectViewTransform(const Quat& q, const Vec3& t, const Vec3& cView);

// (9.5): X_world = M_view^-1 X_view M_view, with M_view^-1 by (9.1) since a
// view matrix is rigid. Throws std::invalid_argument if mView is not rigid.
Mat4 objectWorldTransform(const Mat4& mView, const Mat4& xView);

// The object's new modelling matrix after a manipulation. The reference
// assumes the object had no transform; ours composes with the one it had
// (x0), so a second pick continues where the first left off: the view-space
// motion is applied after x0, and the centre is x0's image of the centre.
Mat4 manipulatedMatrix(const Mat4& x0, const Mat4& mView, const Quat& q, const Vec3& t,
                       const Vec3& cWorld);

// Translation in view space that moves a point at view depth `depth` (the
// distance in front of the eye) by (dx, dy) display pixels in a view h pixels
// tall with vertical view angle `viewAngleDeg`.
Vec3 viewPanOffset(double dx, double dy, double depth, double viewAngleDeg, int h, bool parallel,
                   double parallelScale);

// The new view-space translation after a zoom by `factor`: the object's
// centre (cView + t) moves along the line from the eye (the view-space origin)
// towards it; factor < 1 brings it closer, but never nearer than minDistance.
Vec3 viewZoomOffset(const Vec3& cView, const Vec3& t, double factor, double minDistance);

} // namespace qv
