// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The trackball camera of reference section 9.3 as a plain value: everything
// the VTK camera is derived from. Polyscope-style: copy it, compare it, save it.
#include "math/MathTypes.h"

namespace qv {

struct CameraState {
  Quat qRot{1.0, 0.0, 0.0, 0.0}; // q_rot: the view basis is q_rot e_x, q_rot e_y, q_rot e_z
  Vec3 center{0.0};              // L, the point the trackball turns about
  double zEye = 1.0;             // z_eye, distance from L to the eye before zoom
  Vec3 t{0.0};                   // (t_x, t_y, t_z): pan and zoom in view space
  double viewAngle = 30.0;       // vertical view angle, degrees (VTK's default)
  bool parallel = false;

  bool operator==(const CameraState& o) const {
    return qRot == o.qRot && center == o.center && zEye == o.zEye && t == o.t &&
           viewAngle == o.viewAngle && parallel == o.parallel;
  }
  bool operator!=(const CameraState& o) const { return !(*this == o); }
};

// What a renderer needs: eye E, look-at point, and up vector.
struct CameraFrame {
  Vec3 eye{0.0, 0.0, 1.0};
  Vec3 focal{0.0};
  Vec3 up{0.0, 1.0, 0.0};
  double distance = 1.0;      // |E - focal| = z_eye + t_z
  double parallelScale = 1.0; // half the view height at the focal depth
};

} // namespace qv
