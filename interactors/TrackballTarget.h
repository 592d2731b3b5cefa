// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the trackball's gestures move when it is not the camera: object mode
// implements this. Increments are in view space, as the camera's are.
#include "math/MathTypes.h"

namespace qv {

class TrackballTarget {
public:
  virtual ~TrackballTarget() = default;
  // A drag begins at display point (x, y); the target may grab what is under it.
  virtual void beginDrag(int x, int y) = 0;
  // The trackball increment q_inc (already in the camera's grab convention).
  virtual void rotate(const Quat& qInc) = 0;
  // The cursor moved by (dx, dy) pixels with the right button.
  virtual void pan(double dx, double dy) = 0;
  // Move along the view direction by a zoom factor (< 1: towards the camera).
  virtual void zoom(double factor) = 0;
  virtual void endDrag() = 0;
};

} // namespace qv
