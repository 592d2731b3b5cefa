// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The pure math of the virtual trackball (reference section 9.3). No VTK, no
// Qt: interactors/ turns mouse events into these calls.
#include "math/CameraState.h"

namespace qv {

constexpr double kDefaultBallRadius = 0.8;

// Display point (VTK display coordinates, origin bottom-left) to the unit ball
// vector, on a ball of radius r inside a w x h view. See the .cpp for the formula.
Vec3 projectToBall(double px, double py, int w, int h, double r = kDefaultBallRadius);

// The rotation increment for a drag whose ball vector went from v1 to v2.
// Chosen so the model follows the cursor (see the .cpp for why v1, v2 swap).
Quat trackballIncrement(const Vec3& v1, const Vec3& v2);

// q_rot := q_rot q_inc, renormalized so a long session does not drift.
Quat applyIncrement(const Quat& qRot, const Quat& qInc);

// E, L-hat and v_up from the state, by the reference's formulas.
CameraFrame cameraFrame(const CameraState& s);

// The world-to-view matrix of a frame (a rigid look-at; 9.1's inverse applies).
Mat4 viewMatrix(const CameraFrame& f);

// World units per display pixel at the depth of L, for a view h pixels tall.
double worldPerPixel(const CameraState& s, int h);

// Pan by a cursor move of (dx, dy) pixels: a point at the depth of L stays
// under the cursor.
CameraState pan(const CameraState& s, double dx, double dy, int h);

// Zoom: the eye distance z_eye + t_z is multiplied by `factor` (< 1 moves
// closer). It never reaches L nor goes behind it.
CameraState zoom(const CameraState& s, double factor);

// A zoom factor from a vertical drag of dy pixels in a view h pixels tall:
// dragging up by the full height brings the eye 4x closer, symmetric in log.
double zoomFactorForDrag(double dy, int h);

// The smallest eye distance allowed, relative to z_eye.
constexpr double kMinDistanceFraction = 1e-4;

// The rotation q_rot that looks along `viewDir` (eye towards L) with `up` as
// screen up; `up` is fixed if parallel to viewDir.
Quat orientationLookingAlong(const Vec3& viewDir, const Vec3& up);

// A state that frames a bounding sphere (centre, radius) in a view of the
// given aspect (width / height), keeping the orientation and projection of `s`.
CameraState fitSphere(const CameraState& s, const Vec3& center, double radius, double aspect = 1.0);

} // namespace qv
