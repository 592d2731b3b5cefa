// SPDX-License-Identifier: BSD-3-Clause
#include "math/TrackballMath.h"

#include "math/Quaternion.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace qv {
namespace {
double radians(double deg) {
  return deg * kPi / 180.0;
}
} // namespace

Vec3 projectToBall(double px, double py, int w, int h, double r) {
  // x = (2 p_x - w) / m, y = (2 p_y - h) / m with m = min(w, h), so the ball
  // fits the shorter side and is centred in the view.
  const double m = std::max(1, std::min(w, h));
  // Clamped far beyond any screen, so d^2 cannot overflow and z stays > 0.
  constexpr double kFar = 1e6;
  const double x = std::clamp((2.0 * px - w) / m, -kFar, kFar);
  const double y = std::clamp((2.0 * py - h) / m, -kFar, kFar);
  const double d2 = x * x + y * y;
  // Inside d^2 <= r^2/2 the sphere z = sqrt(r^2 - d^2); outside, the
  // hyperbolic sheet z = r^2 / (2 sqrt(d^2)). The two meet at d^2 = r^2/2 with
  // the same z (r/sqrt(2)), so nothing jumps at the rim, and a cursor far
  // outside the ball still gives a direction (z -> 0, a turn about view z).
  const double z = (d2 <= r * r / 2.0) ? std::sqrt(r * r - d2) : r * r / (2.0 * std::sqrt(d2));
  const Vec3 v(x, y, z);
  return v / glm::length(v); // |v| > 0: z > 0 for any finite cursor
}

Quat trackballIncrement(const Vec3& v1, const Vec3& v2) {
  // The reference rotates v1 onto v2. The camera basis is q_rot, so turning the
  // camera by that moves the model *against* the cursor. We want the world
  // point seen at v1 to be seen at v2 afterwards: R_new v2 = R_old v1, that is
  // R_new = R_old * rot(v2 -> v1). So (9.4) is applied from v2 to v1.
  return rotationBetween(v2, v1);
}

Quat applyIncrement(const Quat& qRot, const Quat& qInc) {
  return renormalize(quatMul(qRot, qInc));
}

CameraFrame cameraFrame(const CameraState& s) {
  const Quat q = renormalize(s.qRot);
  CameraFrame f;
  f.up = rotate(q, Vec3(0, 1, 0));             // v_up = q e_y q*
  const Vec3 right = rotate(q, Vec3(1, 0, 0)); // q e_x q*
  // The reference writes L-hat = t_y v_up + t_x q e_x q*, leaving the centre
  // implicit at the origin; our scenes are not centred there, so L is added.
  f.focal = s.center + s.t.y * f.up + s.t.x * right;
  f.distance = s.zEye + s.t.z;
  f.eye = rotate(q, Vec3(0, 0, f.distance)) + f.focal; // E = q((z_eye + t_z) e_z)q* + L-hat
  f.parallelScale = f.distance * std::tan(radians(s.viewAngle) / 2.0);
  return f;
}

Mat4 viewMatrix(const CameraFrame& f) {
  return glm::lookAt(f.eye, f.focal, f.up);
}

double worldPerPixel(const CameraState& s, int h) {
  const double distance = s.zEye + s.t.z;
  // Perspective and parallel agree at the depth of L: both see a view height
  // of 2 d tan(angle/2) there (parallel scale is derived the same way).
  return 2.0 * distance * std::tan(radians(s.viewAngle) / 2.0) / std::max(1, h);
}

CameraState pan(const CameraState& s, double dx, double dy, int h) {
  CameraState out = s;
  const double k = worldPerPixel(s, h);
  // The scene moves with the cursor, so the camera moves the other way.
  out.t.x -= dx * k;
  out.t.y -= dy * k;
  return out;
}

CameraState zoom(const CameraState& s, double factor) {
  CameraState out = s;
  if (!(factor > 0.0) || !std::isfinite(factor)) {
    return out;
  }
  const double minDistance = kMinDistanceFraction * std::max(s.zEye, 1e-12);
  const double distance = std::max(minDistance, (s.zEye + s.t.z) * factor);
  out.t.z = distance - s.zEye;
  return out;
}

double zoomFactorForDrag(double dy, int h) {
  return std::pow(4.0, -dy / std::max(1, h));
}

Quat orientationLookingAlong(const Vec3& viewDir, const Vec3& upHint) {
  // View z points from L to the eye, against the view direction.
  const Vec3 z = -glm::normalize(viewDir);
  Vec3 up = upHint;
  if (glm::length(glm::cross(z, up)) < 1e-9) {
    up = std::abs(z.y) < 0.9 ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
  }
  const Vec3 x = glm::normalize(glm::cross(up, z));
  const Vec3 y = glm::cross(z, x);
  Mat3 basis;
  basis[0] = x;
  basis[1] = y;
  basis[2] = z;
  return renormalize(glm::quat_cast(basis));
}

CameraState fitSphere(const CameraState& s, const Vec3& center, double radius, double aspect) {
  CameraState out = s;
  out.center = center;
  out.t = Vec3(0.0);
  const double r = radius > 0.0 ? radius : 1.0;
  // The sphere fits the narrower of the two view angles, with a small margin.
  double half = radians(s.viewAngle) / 2.0;
  if (aspect > 0.0 && aspect < 1.0) {
    half = std::atan(std::tan(half) * aspect);
  }
  out.zEye = 1.05 * r / std::sin(half);
  return out;
}

} // namespace qv
