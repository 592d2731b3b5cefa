// SPDX-License-Identifier: BSD-3-Clause
#include "session/OrbitSession.h"

#include "math/Quaternion.h"

#include <cmath>
#include <stdexcept>

namespace qv {

std::optional<OrbitAxis> orbitAxisFromName(const std::string& name) {
  for (OrbitAxis a : {OrbitAxis::Up, OrbitAxis::X, OrbitAxis::Y, OrbitAxis::Z}) {
    if (orbitAxisName(a) == name) {
      return a;
    }
  }
  return std::nullopt;
}

std::string orbitAxisName(OrbitAxis axis) {
  switch (axis) {
  case OrbitAxis::X:
    return "x";
  case OrbitAxis::Y:
    return "y";
  case OrbitAxis::Z:
    return "z";
  case OrbitAxis::Up:
    break;
  }
  return "up";
}

Session makeOrbitSession(const CameraState& start, double seconds, OrbitAxis axis, int turns) {
  if (!(seconds > 0.0) || !std::isfinite(seconds)) {
    throw std::invalid_argument("an orbit needs a positive duration in seconds");
  }
  if (turns < 1) {
    throw std::invalid_argument("an orbit needs at least one turn");
  }
  const Vec3 u = axis == OrbitAxis::X   ? Vec3(1, 0, 0)
                 : axis == OrbitAxis::Y ? Vec3(0, 1, 0)
                 : axis == OrbitAxis::Z ? Vec3(0, 0, 1)
                                        : rotate(start.qRot, Vec3(0, 1, 0));
  // A quarter turn per segment: slerp takes the shorter way, so each segment
  // must stay under half a turn, and quarters keep the closing one exact.
  const int segments = 4 * turns;
  const double spacing = seconds / segments;
  Session s;
  s.closed = true;
  s.cycle = CycleMode::Repeat;
  s.closingDuration = spacing;
  s.keyframeSpacing = spacing;
  for (int k = 0; k < segments; ++k) {
    Keyframe kf;
    kf.time = k * spacing;
    kf.camera = start;
    // A world rotation about u through L: q_rot := r q_rot turns the eye
    // (E - L = q_rot ...) by r and keeps the view relative to it.
    kf.camera.qRot = renormalize(quatMul(quatFromAxisAngle(u, k * kPi / 2.0), start.qRot));
    kf.interpolation = Interpolation::Linear;
    s.keyframes.push_back(kf);
  }
  return s;
}

} // namespace qv
