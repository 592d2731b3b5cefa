// SPDX-License-Identifier: BSD-3-Clause
#include "compute/ComputedFields.h"

#include "compute/Curvature.h"
#include "compute/FanTriangles.h"
#include "compute/Parallel.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace qv {
namespace {

// The names users type, in the order computedFieldNames() gives them.
constexpr std::string_view kNames[] = {"mean-curvature", "gaussian-curvature", "triangle-quality",
                                       "area", "distance"};

Vec3 toVec(const PolyMesh::Point& p) {
  return Vec3(p[0], p[1], p[2]);
}

// Radius ratio 2r/R of a triangle. With r = A/s (s the half perimeter) and
// R = abc/(4A): 2r/R = 8A^2/(s abc) = 4|n|^2/((a+b+c) abc), n the cross
// product (|n| = 2A). The cross product keeps thin triangles accurate where
// Heron's formula cancels. 1 for an equilateral triangle, 0 for a degenerate one.
double radiusRatio(const Vec3& pa, const Vec3& pb, const Vec3& pc) {
  const Vec3 ab = pb - pa, ac = pc - pa, bc = pc - pb;
  const Vec3 n = glm::cross(ab, ac);
  const double a = glm::length(bc), b = glm::length(ac), c = glm::length(ab);
  const double denominator = (a + b + c) * a * b * c;
  if (!(denominator > 0.0)) {
    return 0.0; // coincident corners
  }
  const double q = 4.0 * glm::dot(n, n) / denominator;
  return std::isfinite(q) ? std::clamp(q, 0.0, 1.0) : 0.0;
}

// One value per face from its fan triangles, faces split over the threads
// (each face written by one worker: the same result for any count).
template <class PerTriangle, class Combine>
FieldArray perFace(const PolyMesh& mesh, const char* name, double start, PerTriangle perTriangle,
                   Combine combine) {
  FieldArray field;
  field.name = name;
  field.association = FieldAssociation::Cell;
  field.components = 1;
  field.values.resize(mesh.n_faces());
  const PolyMesh::Point* points = mesh.n_vertices() ? mesh.points() : nullptr;
  const int threads = compute::defaultThreadCount(mesh.n_faces());
  compute::parallelFor(mesh.n_faces(), threads, [&](compute::Range range, int) {
    for (std::size_t f = range.begin; f < range.end; ++f) {
      double value = start;
      compute::forEachFanTriangle(
          mesh, PolyMesh::FaceHandle(static_cast<int>(f)), [&](int a, int b, int c) {
            value =
                combine(value, perTriangle(toVec(points[a]), toVec(points[b]), toVec(points[c])));
          });
      field.values[f] = value;
    }
  });
  return field;
}

} // namespace

std::vector<std::string> computedFieldNames() {
  return std::vector<std::string>(std::begin(kNames), std::end(kNames));
}

bool isComputedFieldName(std::string_view name) {
  return std::find(std::begin(kNames), std::end(kNames), name) != std::end(kNames);
}

FieldArray computeMeanCurvature(const PolyMesh& mesh) {
  return compute::curvatureField(mesh, compute::Curvature::Mean,
                                 compute::defaultThreadCount(mesh.n_faces()));
}

FieldArray computeGaussianCurvature(const PolyMesh& mesh) {
  return compute::curvatureField(mesh, compute::Curvature::Gaussian,
                                 compute::defaultThreadCount(mesh.n_faces()));
}

FieldArray computeTriangleQuality(const PolyMesh& mesh) {
  // A polygon is as good as its worst fan triangle: a sliver anywhere in it
  // is what breaks a simulation or shading, so the minimum is what to show.
  return perFace(mesh, "triangle-quality", 1.0, radiusRatio,
                 [](double acc, double q) { return std::min(acc, q); });
}

FieldArray computeFaceArea(const PolyMesh& mesh) {
  // The fan's areas add up to the polygon's for planar convex faces (the
  // usual ones); for a warped face it is one of its possible areas.
  auto triangleArea = [](const Vec3& a, const Vec3& b, const Vec3& c) {
    return 0.5 * glm::length(glm::cross(b - a, c - a));
  };
  return perFace(mesh, "area", 0.0, triangleArea,
                 [](double acc, double area) { return acc + area; });
}

} // namespace qv
