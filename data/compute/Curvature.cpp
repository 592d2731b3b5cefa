// SPDX-License-Identifier: BSD-3-Clause
#include "compute/Curvature.h"

#include "compute/FanTriangles.h"
#include "compute/Parallel.h"
#include "math/MathTypes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace qv::compute {
namespace {

// A triangle is degenerate when twice its area is below this fraction of its
// longest edge squared: a zero area up to rounding, where a cotangent (dot
// over twice the area) would be infinite or noise.
constexpr double kDegenerate = 1e-12;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The corner function is the inner loop: inlined, a vertex's sums stay in
// registers instead of going through memory at every corner.
#if defined(__GNUC__)
#define QV_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define QV_ALWAYS_INLINE inline
#endif

// What a vertex gathers from its triangles for the mean curvature.
struct MeanSums {
  Vec3 laplacian{0.0}; // sum of (cot a + cot b)(x_i - x_j) over the edges
  Vec3 normal{0.0};    // sum of the triangles' area vectors (twice area x normal)
  double area = 0.0;   // mixed Voronoi area
};

// ... and for the Gaussian curvature.
struct GaussianSums {
  double angle = 0.0; // sum of the corner angles
  double area = 0.0;  // mixed Voronoi area
};

Vec3 toVec(const PolyMesh::Point& p) {
  return Vec3(p[0], p[1], p[2]);
}

// Adds corner a of triangle (a, b, c) (in the face's orientation) to a's sums.
// Edge ab is opposite c and ac opposite b: a's Laplacian gets
// cot c (a - b) + cot b (a - c). Its mixed area (Meyer et al., section 3.3)
// is its Voronoi region when no angle is obtuse, else half the triangle when
// the angle at a is obtuse and a quarter when another one is.
template <Curvature Kind, class Sums>
QV_ALWAYS_INLINE void addCorner(const PolyMesh::Point* points, int a, int b, int c, Sums& sums) {
  const Vec3 pa = toVec(points[a]), pb = toVec(points[b]), pc = toVec(points[c]);
  const Vec3 ab = pb - pa, ac = pc - pa, bc = pc - pb;
  const Vec3 areaVector = glm::cross(ab, ac);
  const double twiceArea = glm::length(areaVector);
  const double da = glm::dot(ab, ac);
  if constexpr (Kind == Curvature::Gaussian) {
    // A degenerate triangle's angles (0, 0 and pi, or zeros) are still right,
    // and atan2 divides by nothing: they stay in the angle sum, so a vertex on
    // a collapsed triangle keeps its true angle defect. Only the triangle's
    // (zero) area is left out below.
    sums.angle += std::atan2(twiceArea, da);
  }
  const double lab = glm::dot(ab, ab), lac = glm::dot(ac, ac), lbc = glm::dot(bc, bc);
  if (!(twiceArea > kDegenerate * std::max({lab, lac, lbc}))) {
    return; // degenerate: its cotangents would be infinite, so it is skipped
  }
  const double db = -glm::dot(ab, bc), dc = glm::dot(ac, bc);
  const double inv = 1.0 / twiceArea;
  const double cotb = db * inv, cotc = dc * inv;
  if (da < 0.0) {
    sums.area += 0.25 * twiceArea;
  } else if (db < 0.0 || dc < 0.0) {
    sums.area += 0.125 * twiceArea;
  } else {
    sums.area += 0.125 * (lab * cotc + lac * cotb);
  }
  if constexpr (Kind == Curvature::Mean) {
    sums.laplacian -= cotc * ab + cotb * ac;
    sums.normal += areaVector;
  }
}

// The mean curvature from the sums: the Laplacian K = L / (2A) is 2H times
// the normal, so H = |L| / (4A), negative where L points against the normal
// of the faces (a sphere whose faces point inward).
double curvatureOf(const MeanSums& s) {
  const double h = glm::length(s.laplacian) / (4.0 * s.area);
  return glm::dot(s.laplacian, s.normal) < 0.0 ? -h : h;
}

// The Gaussian curvature from the sums: the angle defect over the area.
double curvatureOf(const GaussianSums& s) {
  return (2.0 * kPi - s.angle) / s.area;
}

// The curvature at one vertex, gathered from the faces around it: walking
// OpenMesh's halfedge arrays directly (outgoing halfedge, then
// next(opposite(h)) to the next face), no circulator objects. A triangle
// gives its corner at once; a polygon is split into the fan its face
// starts at (FanTriangles.h), the same fan for each of its vertices, and the
// vertex takes the fan triangles it is a corner of.
template <Curvature Kind, class Sums>
double vertexCurvature(const PolyMesh& mesh, const PolyMesh::Point* points,
                       PolyMesh::VertexHandle vh) {
  // A boundary vertex's faces do not close around it: the sums there are a
  // part of the operator, not a curvature, so no honest value exists.
  // is_boundary is also true for an isolated vertex (no faces at all).
  if (mesh.is_boundary(vh)) {
    return kNaN;
  }
  const int v = vh.idx();
  Sums sums;
  const PolyMesh::HalfedgeHandle first = mesh.halfedge_handle(vh);
  PolyMesh::HalfedgeHandle h = first;
  do {
    const PolyMesh::HalfedgeHandle next = mesh.next_halfedge_handle(h);
    const PolyMesh::HalfedgeHandle afterNext = mesh.next_halfedge_handle(next);
    if (mesh.next_halfedge_handle(afterNext) == h) {
      addCorner<Kind>(points, v, mesh.to_vertex_handle(h).idx(), mesh.to_vertex_handle(next).idx(),
                      sums);
    } else {
      forEachFanTriangle(mesh, mesh.face_handle(h), [&](int a, int b, int c) {
        if (a == v) {
          addCorner<Kind>(points, a, b, c, sums);
        } else if (b == v) {
          addCorner<Kind>(points, b, c, a, sums);
        } else if (c == v) {
          addCorner<Kind>(points, c, a, b, sums);
        }
      });
    }
    h = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h));
  } while (h != first);
  if (!(sums.area > 0.0)) {
    return kNaN; // only degenerate triangles around it
  }
  const double value = curvatureOf(sums);
  return std::isfinite(value) ? value : kNaN;
}

// Every vertex gathers its own value and writes only its own slot, so the
// result does not depend on how the vertices are split over the threads (each
// vertex adds its faces in the same order, around it, whatever the split);
// and nothing but the output is allocated. Each triangle is evaluated once per
// corner, which costs less than a per-vertex accumulation buffer (56 bytes a
// vertex) or a flat copy of the triangles would in fresh memory.
template <Curvature Kind, class Sums>
void computeInto(const PolyMesh& mesh, int threads, std::vector<double>& values) {
  const PolyMesh::Point* points = mesh.n_vertices() ? mesh.points() : nullptr;
  parallelFor(mesh.n_vertices(), threads, [&](Range range, int) {
    for (std::size_t i = range.begin; i < range.end; ++i) {
      values[i] =
          vertexCurvature<Kind, Sums>(mesh, points, PolyMesh::VertexHandle(static_cast<int>(i)));
    }
  });
}

} // namespace

FieldArray curvatureField(const PolyMesh& mesh, Curvature kind, int threads) {
  FieldArray field;
  field.association = FieldAssociation::Point;
  field.components = 1;
  field.values.resize(mesh.n_vertices());
  if (kind == Curvature::Mean) {
    field.name = "mean-curvature";
    computeInto<Curvature::Mean, MeanSums>(mesh, threads, field.values);
  } else {
    field.name = "gaussian-curvature";
    computeInto<Curvature::Gaussian, GaussianSums>(mesh, threads, field.values);
  }
  return field;
}

} // namespace qv::compute
