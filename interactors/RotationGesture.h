// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a rotating drag composes, in each rotation mode (NavigationMath.h),
// and how the motion it ends with keeps going as a spin. The style owns one
// and turns its increments into camera or object moves (q := q q_inc, 9.3).
#include "math/NavigationMath.h"

namespace qv {

class RotationGesture {
public:
  void setMode(RotationMode mode) { mode_ = mode; }
  RotationMode mode() const { return mode_; }

  // The turntable's up axis: fixed until set again (the style sets it from
  // the view's up when the mode is chosen and after a preset view), so
  // drag after drag turns about the same axis.
  void setUpAxis(const Vec3& up) { up_ = up; }
  const Vec3& upAxis() const { return up_; }
  // The view's up (of camera orientation q) as the axis, in turntable mode.
  void takeUpAxisFrom(const Quat& q);
  // Before a camera turn: a view rolled against the axis since (a session,
  // a bookmark, a pasted or linked view) gives its up as the new axis, so the
  // turntable does not snap the roll back.
  void followView(const Quat& q);

  // A press: the orientation the drag starts from (the camera's q_rot, or the
  // identity for an object, whose up is then the view's), the ball vector
  // and the display point under the cursor.
  void begin(const Quat& orientation, const Vec3& ball, double x, double y, bool object);
  // A move to ball vector `ball` at display point (x, y) in a view `h` tall:
  // the increment to compose. Also remembered as the spin's motion.
  Quat move(const Vec3& ball, double x, double y, int h);
  // Turns the camera by a fixed angle as a key does: (dx, dy) the screen
  // direction of the turn (the turntable turns by azimuth for dx, elevation
  // for dy, about its up axis).
  Quat turn(const Quat& orientation, double dx, double dy, double angle) const;

  // Whether the last move moved at all (a spin is worth starting).
  bool hasMotion() const;
  // The spin's increment for `fraction` of the last move's motion (1: the
  // same increment again, as a replayed TimerEvent gives; the style scales
  // by elapsed time over the move's interval, so spin speed is per second).
  Quat spinStep(double fraction);
  void stop();

private:
  Quat advance(const Quat& target); // the increment to target; tracks current_
  Vec3 turntableUp() const;

  RotationMode mode_ = RotationMode::Incremental;
  Vec3 up_{0, 1, 0};
  bool object_ = false;
  Quat press_{1, 0, 0, 0};   // orientation at the press
  Quat current_{1, 0, 0, 0}; // orientation the increments have built since
  Vec3 pressBall_{0, 0, 1}, lastBall_{0, 0, 1};
  double lastX_ = 0, lastY_ = 0;
  // The last motion: an increment (incremental, anchored) or an azimuth and
  // elevation (turntable, whose spin must keep its up axis).
  Quat lastInc_{1, 0, 0, 0};
  double lastAzimuth_ = 0, lastElevation_ = 0;
};

} // namespace qv
