// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The section plane (issue 18): a plane that cuts every object, keeping the
// geometry on the side its normal points into. A plain value, as the camera
// is: the scene holds one, key frames store it, the ParaView script repeats
// it. Pure functions; the views draw it (interactors/SectionPlaneOutline).
#include "math/MathTypes.h"

#include <string>

namespace qv {

struct SectionPlane {
  bool enabled = false;
  Vec3 origin{0.0};
  Vec3 normal{0.0, 0.0, 1.0}; // unit length

  bool operator==(const SectionPlane& o) const {
    return enabled == o.enabled && origin == o.origin && normal == o.normal;
  }
  bool operator!=(const SectionPlane& o) const { return !(*this == o); }
};

// Why (origin, normal) is not a plane ("the normal is zero", "the origin is
// not finite"), or "" when it is one.
std::string sectionPlaneProblem(const Vec3& origin, const Vec3& normal);
// An enabled plane with the normal made unit length. Throws
// std::invalid_argument with sectionPlaneProblem()'s text.
SectionPlane makeSectionPlane(const Vec3& origin, const Vec3& normal);

// The plane `c` shows: through the trackball centre L, facing the camera.
// Its normal is the view direction (away from the eye), so the half in front
// of L is removed and the cut faces the user; a plane whose normal pointed
// at the eye would keep the near half and show nothing new.
SectionPlane planeFacingView(const Vec3& center, const Vec3& viewDirection);

// Shift+C: the same plane keeping the other side.
SectionPlane flipped(const SectionPlane& p);

// n . (x - o): positive on the kept side.
double signedDistance(const SectionPlane& p, const Vec3& x);

// The plane as a frame: the rotation `spin` (which must take +z onto the
// normal) about the origin. planeFrame(p) uses the shortest such rotation
// (9.4).
Mat4 planeFrame(const SectionPlane& p, const Quat& spin);
Mat4 planeFrame(const SectionPlane& p);
// Back from a frame moved in object mode: origin = its translation, normal =
// its image of +z (a manipulated frame is rigid, (9.5)/(9.6)).
SectionPlane planeFromFrame(const Mat4& frame, bool enabled);

// The plane in an object's own coordinates when the object is drawn with
// `matrix` (affine, invertible): x = M y keeps n . (My - o) >= 0, that is
// (A^T n) . (y - M^-1 o) >= 0. The ParaView script clips each mesh before its
// transform, so it needs this.
SectionPlane planeInObjectSpace(const SectionPlane& p, const Mat4& matrix);

// Key frames: the normal turns along the shortest arc from a's to b's ((9.4),
// slerped; opposite normals turn about an axis perpendicular to both, as
// rotationBetween() chooses), the origin moves linearly. A flag cannot blend:
// a's `enabled` holds until b (u = 1 gives b exactly).
SectionPlane interpolatePlane(const SectionPlane& a, const SectionPlane& b, double u);

} // namespace qv
