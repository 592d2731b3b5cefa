// SPDX-License-Identifier: BSD-3-Clause
#include "math/NavigationMath.h"

#include "math/Quaternion.h"
#include "math/TrackballMath.h"

#include <algorithm>
#include <cmath>

namespace qv {

std::string rotationModeName(RotationMode m) {
  switch (m) {
  case RotationMode::Anchored:
    return "anchored";
  case RotationMode::Turntable:
    return "turntable";
  case RotationMode::Incremental:
    break;
  }
  return "incremental";
}

std::optional<RotationMode> rotationModeFromName(const std::string& name) {
  for (RotationMode m :
       {RotationMode::Incremental, RotationMode::Anchored, RotationMode::Turntable}) {
    if (rotationModeName(m) == name) {
      return m;
    }
  }
  return std::nullopt;
}

Quat anchoredRotation(const Quat& qPress, const Vec3& vPress, const Vec3& vNow) {
  return applyIncrement(qPress, trackballIncrement(vPress, vNow));
}

double turntableRadiansPerPixel(int viewHeight) {
  return kPi / std::max(1, viewHeight);
}

Quat turntableRotation(const Quat& q, const Vec3& up0In, double azimuth, double elevation) {
  const Vec3 up0 = glm::normalize(up0In);
  const Vec3 back = rotate(q, Vec3(0, 0, 1)); // from L towards the eye
  // The eye's direction in spherical terms about up0: polar angle phi from
  // up0 and a horizontal direction h. At a pole h comes from the screen's up
  // (the eye above L sees up0's horizontal opposite on screen's up).
  const double phi = std::acos(std::clamp(glm::dot(back, up0), -1.0, 1.0));
  Vec3 h = back - glm::dot(back, up0) * up0;
  if (glm::length(h) < 1e-12) {
    const Vec3 screenUp = rotate(q, Vec3(0, 1, 0));
    h = (glm::dot(back, up0) > 0 ? -1.0 : 1.0) * (screenUp - glm::dot(screenUp, up0) * up0);
  }
  h = glm::normalize(h);
  // Azimuth: the eye turns about up0; elevation: the polar angle grows as
  // the eye goes down, and stops short of either pole.
  h = rotate(quatFromAxisAngle(up0, azimuth), h);
  const double phiNew =
      std::clamp(phi + elevation, kTurntablePoleMargin, kPi - kTurntablePoleMargin);
  const Vec3 backNew = std::cos(phiNew) * up0 + std::sin(phiNew) * h;
  return orientationLookingAlong(-backNew, up0);
}

Quat screenTurnIncrement(double dx, double dy, double angle) {
  const double len = std::hypot(dx, dy);
  if (!(len > 0.0) || angle == 0.0) {
    return quatIdentity();
  }
  // The ball vector a drag in that direction reaches at `angle` from the
  // centre: the same increment the trackball composes for it.
  const Vec3 to(std::sin(angle) * dx / len, std::sin(angle) * dy / len, std::cos(angle));
  return trackballIncrement(Vec3(0, 0, 1), to);
}

Quat rollIncrement(double angle) {
  // The camera turns against the scene: clockwise about its own axis.
  return quatFromAxisAngle(Vec3(0, 0, 1), -angle);
}

double sweptAngle(double cx, double cy, double x0, double y0, double x1, double y1) {
  const double ax = x0 - cx, ay = y0 - cy, bx = x1 - cx, by = y1 - cy;
  if ((ax == 0.0 && ay == 0.0) || (bx == 0.0 && by == 0.0)) {
    return 0.0;
  }
  return std::atan2(ax * by - ay * bx, ax * bx + ay * by);
}

CameraState zoomTowards(const CameraState& s, double factor, double dx, double dy, int h) {
  const CameraState zoomed = zoom(s, factor);
  // zoom() may clamp; the pan uses the factor it really applied. The point
  // under the cursor went from dx to dx / f pixels; panning by the
  // difference puts it back.
  const double f = (zoomed.zEye + zoomed.t.z) / (s.zEye + s.t.z);
  return pan(zoomed, dx * (1.0 - 1.0 / f), dy * (1.0 - 1.0 / f), h);
}

FocusTransition focusTransition(const CameraState& s, const Vec3& point) {
  const CameraFrame f = cameraFrame(s);
  const Vec3 toEye = rotate(s.qRot, Vec3(0, 0, 1));
  FocusTransition t;
  t.from = s;
  t.from.center = f.focal;
  t.from.zEye = f.distance;
  t.from.t = Vec3(0.0);
  t.to = t.from;
  t.to.center = point;
  t.to.zEye = std::max(glm::dot(f.eye - point, toEye), kMinDistanceFraction * f.distance);
  return t;
}

CameraState focusAt(const FocusTransition& f, double s) {
  const double e = s * s * (3.0 - 2.0 * s);
  CameraState st = f.from;
  st.center = glm::mix(f.from.center, f.to.center, e);
  st.zEye = std::exp(glm::mix(std::log(f.from.zEye), std::log(f.to.zEye), e));
  return st;
}

void boundingSphere(const double b[6], Vec3& center, double& radius) {
  center = Vec3(0.0);
  radius = 1.0;
  if (b[0] <= b[1]) {
    center = Vec3((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2);
    radius = 0.5 * glm::length(Vec3(b[1] - b[0], b[3] - b[2], b[5] - b[4]));
  }
}

} // namespace qv
