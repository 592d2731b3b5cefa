// SPDX-License-Identifier: BSD-3-Clause
#include "mesh/Primitives.h"

#include "math/MathTypes.h"

#include <cmath>
#include <vector>

namespace qv {
namespace {

PolyMesh::Point toPoint(const Vec3& p) {
  return PolyMesh::Point(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
}

} // namespace

// u wraps around; v wraps if `wrapV` (see the header).
PolyMesh quadGridMesh(int nu, int nv, bool wrapV, const std::vector<Vec3>& points, bool reversed) {
  PolyMesh mesh;
  const int rows = wrapV ? nv : nv + 1;
  std::vector<PolyMesh::VertexHandle> vh;
  vh.reserve(points.size());
  for (const Vec3& p : points) {
    vh.push_back(mesh.add_vertex(toPoint(p)));
  }
  auto at = [&](int i, int j) {
    return vh[static_cast<std::size_t>(((j % rows) * nu) + (i % nu))];
  };
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      if (reversed) {
        mesh.add_face({at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
      } else {
        mesh.add_face({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  }
  computeNormals(mesh);
  return mesh;
}

PolyMesh makeTrefoilKnot(int segments, int sides, double tubeRadius) {
  auto curve = [](double s) {
    return Vec3(std::sin(s) + 2.0 * std::sin(2.0 * s), std::cos(s) - 2.0 * std::cos(2.0 * s),
                -std::sin(3.0 * s));
  };
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(segments * sides));
  for (int j = 0; j < segments; ++j) {
    const double s = 2.0 * kPi * j / segments;
    const double h = 1e-4;
    const Vec3 c = curve(s);
    const Vec3 tangent = glm::normalize(curve(s + h) - curve(s - h));
    // A frame from the curvature direction; the trefoil has no inflection, so
    // it never degenerates.
    const Vec3 second = curve(s + h) - 2.0 * c + curve(s - h);
    const Vec3 normal = glm::normalize(second - glm::dot(second, tangent) * tangent);
    const Vec3 binormal = glm::cross(tangent, normal);
    for (int i = 0; i < sides; ++i) {
      const double a = 2.0 * kPi * i / sides;
      points.push_back(c + tubeRadius * (std::cos(a) * normal - std::sin(a) * binormal));
    }
  }
  // Reversed, so the quads face outwards: a section plane shows the inside
  // of a cut by its back faces, and the forward order's point inwards.
  return quadGridMesh(sides, segments, true, points, true);
}

} // namespace qv
