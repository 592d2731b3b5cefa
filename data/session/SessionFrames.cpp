// SPDX-License-Identifier: BSD-3-Clause
#include "session/SessionFrames.h"

#include "session/SessionInterpolation.h"

#include <cmath>
#include <stdexcept>

namespace qv {

double exportLength(const Session& s) {
  const double d = sessionDuration(s);
  return s.cycle == CycleMode::PingPong ? 2.0 * d : d;
}

int exportFrameCount(const Session& s, double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps)) {
    throw std::invalid_argument("frame rate must be a positive number");
  }
  if (s.keyframes.empty()) {
    return 0;
  }
  // A tiny epsilon so a length that is a whole number of frames keeps its last one.
  const double frames = std::floor(exportLength(s) * fps + 1e-9);
  if (frames > 1e7) {
    throw std::invalid_argument("the export would have more than 10 million frames");
  }
  return static_cast<int>(frames) + 1;
}

double exportFrameTime(int frame, double fps) {
  return frame / fps;
}

} // namespace qv
