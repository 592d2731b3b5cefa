// SPDX-License-Identifier: BSD-3-Clause
#include "TestShapes.h"

#include "math/MathTypes.h"
#include "mesh/Primitives.h"

#include <cmath>
#include <vector>

namespace qvtest {
namespace {
using qv::computeNormals;
using qv::kPi;
using qv::Vec3;

PolyMesh::Point toPoint(const Vec3& p) {
  return PolyMesh::Point(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
}
} // namespace

PolyMesh makeCube() {
  PolyMesh mesh;
  PolyMesh::VertexHandle v[8];
  for (int i = 0; i < 8; ++i) {
    v[i] = mesh.add_vertex(PolyMesh::Point(float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)));
  }
  mesh.add_face({v[0], v[2], v[3], v[1]}); // z = 0, normal -z
  mesh.add_face({v[4], v[5], v[7], v[6]}); // z = 1, normal +z
  mesh.add_face({v[0], v[1], v[5], v[4]}); // y = 0, normal -y
  mesh.add_face({v[2], v[6], v[7], v[3]}); // y = 1, normal +y
  mesh.add_face({v[0], v[4], v[6], v[2]}); // x = 0, normal -x
  mesh.add_face({v[1], v[3], v[7], v[5]}); // x = 1, normal +x
  computeNormals(mesh);
  return mesh;
}

PolyMesh makeTorus(int ringSegments, int tubeSegments, double R, double r) {
  std::vector<Vec3> points;
  for (int j = 0; j < ringSegments; ++j) {
    const double u = 2.0 * kPi * j / ringSegments;
    for (int i = 0; i < tubeSegments; ++i) {
      const double v = 2.0 * kPi * i / tubeSegments;
      const double rho = R + r * std::cos(v);
      points.emplace_back(rho * std::cos(u), rho * std::sin(u), r * std::sin(v));
    }
  }
  return qv::quadGridMesh(tubeSegments, ringSegments, true, points);
}

PolyMesh makeOpenCylinder(int segments, int stacks, double radius, double height) {
  std::vector<Vec3> points;
  for (int j = 0; j <= stacks; ++j) {
    const double z = height * j / stacks;
    for (int i = 0; i < segments; ++i) {
      const double a = -2.0 * kPi * i / segments; // clockwise seen from +z: outward quads
      points.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
    }
  }
  return qv::quadGridMesh(segments, stacks, false, points);
}

PolyMesh makeSphere(int slices, int stacks, double radius) {
  PolyMesh mesh;
  std::vector<PolyMesh::VertexHandle> ring;
  const auto top = mesh.add_vertex(PolyMesh::Point(0, 0, float(radius)));
  for (int j = 1; j < stacks; ++j) {
    const double th = kPi * j / stacks;
    for (int i = 0; i < slices; ++i) {
      const double ph = 2.0 * kPi * i / slices;
      ring.push_back(mesh.add_vertex(toPoint(
          radius * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)))));
    }
  }
  const auto bottom = mesh.add_vertex(PolyMesh::Point(0, 0, float(-radius)));
  auto at = [&](int j, int i) {
    return ring[static_cast<std::size_t>((j - 1) * slices + (i % slices))];
  };
  for (int i = 0; i < slices; ++i) {
    mesh.add_face({top, at(1, i), at(1, i + 1)});
    mesh.add_face({bottom, at(stacks - 1, i + 1), at(stacks - 1, i)});
  }
  for (int j = 1; j < stacks - 1; ++j) {
    for (int i = 0; i < slices; ++i) {
      mesh.add_face({at(j, i), at(j + 1, i), at(j + 1, i + 1), at(j, i + 1)});
    }
  }
  computeNormals(mesh);
  return mesh;
}

} // namespace qvtest
