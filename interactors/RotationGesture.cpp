// SPDX-License-Identifier: BSD-3-Clause
#include "RotationGesture.h"

#include "math/Quaternion.h"
#include "math/TrackballMath.h"

#include <cmath>

namespace qv {

void RotationGesture::begin(const Quat& orientation, const Vec3& ball, double x, double y,
                            bool object) {
  object_ = object;
  press_ = current_ = orientation;
  pressBall_ = lastBall_ = ball;
  lastX_ = x;
  lastY_ = y;
  stop();
}

void RotationGesture::takeUpAxisFrom(const Quat& q) {
  if (mode_ == RotationMode::Turntable) {
    up_ = rotate(q, Vec3(0, 1, 0));
  }
}

void RotationGesture::followView(const Quat& q) {
  if (std::abs(glm::dot(rotate(q, Vec3(1, 0, 0)), up_)) > 1e-6) {
    takeUpAxisFrom(q);
  }
}

namespace {
// The increment that takes orientation `from` to `to` (from inc = to).
Quat incrementBetween(const Quat& from, const Quat& to) {
  return renormalize(quatMul(quatConjugate(from), to));
}
} // namespace

Vec3 RotationGesture::turntableUp() const {
  // An object's up is the view's up at the press (its identity start).
  return object_ ? Vec3(0, 1, 0) : up_;
}

Quat RotationGesture::advance(const Quat& target) {
  const Quat inc = incrementBetween(current_, target);
  current_ = applyIncrement(current_, inc);
  return inc;
}

Quat RotationGesture::move(const Vec3& ball, double x, double y, int h) {
  Quat inc = quatIdentity();
  switch (mode_) {
  case RotationMode::Incremental:
    inc = trackballIncrement(lastBall_, ball); // the reference's step
    current_ = applyIncrement(current_, inc);
    break;
  case RotationMode::Anchored:
    inc = advance(anchoredRotation(press_, pressBall_, ball));
    break;
  case RotationMode::Turntable: {
    // Cursor right: the model's front follows it, so the eye turns the
    // other way about up; cursor up: the eye goes down.
    const double k = turntableRadiansPerPixel(h);
    lastAzimuth_ = -(x - lastX_) * k;
    lastElevation_ = (y - lastY_) * k;
    inc = advance(turntableRotation(current_, turntableUp(), lastAzimuth_, lastElevation_));
    break;
  }
  }
  lastBall_ = ball;
  lastX_ = x;
  lastY_ = y;
  lastInc_ = inc;
  return inc;
}

Quat RotationGesture::turn(const Quat& orientation, double dx, double dy, double angle) const {
  if (mode_ != RotationMode::Turntable) {
    return screenTurnIncrement(dx, dy, angle);
  }
  const double len = std::sqrt(dx * dx + dy * dy);
  if (len == 0.0) {
    return quatIdentity();
  }
  const Quat target = turntableRotation(orientation, up_, -angle * dx / len, angle * dy / len);
  return incrementBetween(orientation, target);
}

bool RotationGesture::hasMotion() const {
  return quatAngle(lastInc_) > 1e-12;
}

Quat RotationGesture::spinStep(double fraction) {
  if (mode_ == RotationMode::Turntable) {
    return advance(turntableRotation(current_, turntableUp(), lastAzimuth_ * fraction,
                                     lastElevation_ * fraction));
  }
  Quat inc = lastInc_;
  if (fraction != 1.0) {
    // The same axis, the angle scaled: the shorter way round, as canonical.
    const Quat c = canonical(renormalize(lastInc_));
    const double len = glm::length(quatVector(c));
    inc = len > 0.0 ? quatFromAxisAngle(quatVector(c) / len, quatAngle(c) * fraction)
                    : quatIdentity();
  }
  current_ = applyIncrement(current_, inc);
  return inc;
}

void RotationGesture::stop() {
  lastInc_ = quatIdentity();
  lastAzimuth_ = lastElevation_ = 0.0;
}

} // namespace qv
