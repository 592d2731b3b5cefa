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

void playDataTime(Session& s, double from, double to) {
  if (s.keyframes.empty()) {
    return;
  }
  if (s.closed) {
    // One more quarter turn from the last key frame: the first key frame's
    // orientation, reached the way the closing segment went.
    const Keyframe& last = s.keyframes.back();
    Keyframe end = s.keyframes.front();
    end.time = last.time + closingSegmentDuration(s);
    if (s.keyframes.size() > 1) {
      const Quat step =
          quatMul(last.camera.qRot, quatConjugate(s.keyframes[s.keyframes.size() - 2].camera.qRot));
      end.camera.qRot = renormalize(quatMul(step, last.camera.qRot));
    }
    s.keyframes.push_back(end);
    s.closed = false;
    s.closingDuration.reset();
  }
  // A film of a run plays it once: repeating, its last frame would wrap to
  // the first time.
  s.cycle = CycleMode::Once;
  const double t0 = s.keyframes.front().time;
  const double length = s.keyframes.back().time - t0;
  for (Keyframe& k : s.keyframes) {
    const double u = length > 0.0 ? (k.time - t0) / length : 1.0;
    k.dataTime = from + u * (to - from);
  }
}

} // namespace qv
