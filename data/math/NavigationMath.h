// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Navigation beyond the reference's incremental trackball: path-independent
// (anchored) rotation, a turntable, roll, fixed-angle key turns and zoom
// towards the cursor. Pure math on the CameraState of (9.3) and the
// increments the style composes as q_rot := q_rot q_inc.
#include "math/CameraState.h"

#include <optional>
#include <string>

namespace qv {

enum class RotationMode {
  Incremental, // the reference: q_inc from (9.4) between consecutive ball vectors
  Anchored,    // q_press q(v_press -> v_now): closed drags return exactly
  Turntable,   // azimuth about a fixed up axis, elevation about the view's right
};

std::string rotationModeName(RotationMode m); // "incremental", "anchored", "turntable"
std::optional<RotationMode> rotationModeFromName(const std::string& name);

// Anchored: the orientation for a drag that pressed at ball vector vPress
// with orientation qPress and is now at vNow. The same increment as the
// reference's (9.4) step, taken from the press point, so it depends only on
// where the drag is, not on the path or the number of events.
Quat anchoredRotation(const Quat& qPress, const Vec3& vPress, const Vec3& vNow);

// How far from the poles a turntable's elevation stays (radians): looking
// straight along the up axis would leave the screen's up undefined and flip.
constexpr double kTurntablePoleMargin = 1e-3;
// Radians of turn per pixel of a turntable drag: the view's height is 180°.
double turntableRadiansPerPixel(int viewHeight);

// Turntable: the eye turns by `azimuth` about up0 through L, then by
// `elevation` towards up0 (positive: the eye goes down, as the model's front
// follows a cursor moving up), clamped kTurntablePoleMargin short of the
// poles. The result always has up0 in its screen's vertical plane (right is
// perpendicular to up0) and up0 pointing up on screen, so it never flips.
Quat turntableRotation(const Quat& q, const Vec3& up0, double azimuth, double elevation);

// The increment that turns the view by `angle` as a drag in that screen
// direction would: (dx, dy) is a direction on screen (display coordinates,
// y up), not necessarily unit. Its angle is exactly `angle`.
Quat screenTurnIncrement(double dx, double dy, double angle);

// The increment that rolls the view about its axis so the scene turns by
// `angle` counter-clockwise on screen.
Quat rollIncrement(double angle);

// The counter-clockwise angle a cursor swept about the view centre (cx, cy)
// moving from (x0, y0) to (x1, y1); 0 at the centre itself.
double sweptAngle(double cx, double cy, double x0, double y0, double x1, double y1);

// Zoom by `factor` (as zoom()) towards a cursor (dx, dy) pixels from the
// view's centre: the point at L's depth under the cursor stays under it.
CameraState zoomTowards(const CameraState& s, double factor, double dx, double dy, int h);

// The double-click focus transition: the same camera written with t = 0 (so
// only the centre and the distance move), and the camera whose centre is
// `point` with the eye at the point's depth along the view direction.
struct FocusTransition {
  CameraState from, to;
};
FocusTransition focusTransition(const CameraState& s, const Vec3& point);
// The transition at s in [0, 1], eased (smoothstep); the distance moves in
// log space so a near target does not rush.
CameraState focusAt(const FocusTransition& f, double s);

// The sphere about an axis-aligned box {xmin, xmax, ymin, ymax, zmin, zmax}
// (VTK's bounds); an empty box (min > max) gives the unit sphere at 0.
void boundingSphere(const double bounds[6], Vec3& center, double& radius);

} // namespace qv
