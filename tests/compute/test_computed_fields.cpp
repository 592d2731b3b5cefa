// SPDX-License-Identifier: BSD-3-Clause
// Fields computed from the geometry (issue 15): curvature against shapes whose
// curvature is known (spheres, a cylinder, a plane, a torus), quality and
// area against hand-computed triangles, distance between concentric spheres.
#include "TestShapes.h"
#include "compute/ComputedFields.h"
#include "compute/Curvature.h"
#include "compute/DistanceField.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <gtest/gtest.h>
#include <stdexcept>
#include <vector>

namespace {

using qv::FieldArray;
using qv::PolyMesh;
using qvtest::makeSphere;

// Relative error of a curvature field against `expected` over the vertices
// `keep` accepts: the median (the typical vertex) and the maximum (the worst).
struct ErrorStats {
  double median = 0.0;
  double max = 0.0;
  std::size_t count = 0;
};

template <class Keep>
ErrorStats relativeErrors(const PolyMesh& mesh, const FieldArray& field, double expected,
                          Keep keep) {
  std::vector<double> errors;
  for (auto vh : mesh.vertices()) {
    if (keep(mesh.point(vh))) {
      const double value = field.values[static_cast<std::size_t>(vh.idx())];
      errors.push_back(std::isfinite(value) ? std::abs(value - expected) / std::abs(expected)
                                            : HUGE_VAL);
    }
  }
  ErrorStats s;
  s.count = errors.size();
  if (errors.empty()) {
    return s;
  }
  std::sort(errors.begin(), errors.end());
  s.median = errors[errors.size() / 2];
  s.max = errors.back();
  return s;
}

// Vertices at polar angles 30..150 degrees: away from the poles, where the
// UV sphere's triangle fans and thin quads are far from a uniform sampling.
auto awayFromPoles(double radius) {
  return [radius](const PolyMesh::Point& p) {
    return std::abs(p[2]) <= 0.866 * radius;
  };
}

// The same mesh with every face's vertex order reversed (normals inward),
// each face still starting at the same vertex so its fan keeps its diagonals.
PolyMesh reversedCopy(const PolyMesh& mesh) {
  PolyMesh out;
  for (auto vh : mesh.vertices()) {
    out.add_vertex(mesh.point(vh));
  }
  for (auto fh : mesh.faces()) {
    std::vector<PolyMesh::VertexHandle> vs;
    for (auto vh : mesh.fv_range(fh)) {
      vs.push_back(vh);
    }
    std::reverse(vs.begin() + 1, vs.end());
    out.add_face(vs);
  }
  return out;
}

// `mesh` with its faces pointing away from the z axis: as it is when OpenMesh's
// normal of face 0 (computed by the shape) points away from the axis, else
// reversed. The cylinder and torus of TestShapes are built inward.
PolyMesh outwardFromZAxis(const PolyMesh& mesh) {
  const PolyMesh::FaceHandle f0(0);
  const auto c = mesh.calc_face_centroid(f0);
  const auto n = mesh.calc_face_normal(f0);
  return n[0] * c[0] + n[1] * c[1] > 0.0f ? mesh : reversedCopy(mesh);
}

// One face of three points.
PolyMesh triangle(PolyMesh::Point a, PolyMesh::Point b, PolyMesh::Point c) {
  PolyMesh mesh;
  mesh.add_face(mesh.add_vertex(a), mesh.add_vertex(b), mesh.add_vertex(c));
  return mesh;
}

// A flat grid of (n+1)^2 vertices spaced `step` in the plane z = 0, each cell
// split along one diagonal (counter-clockwise from +z).
PolyMesh planeGrid(int n, float step) {
  PolyMesh mesh;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      mesh.add_vertex(PolyMesh::Point(step * float(i), step * float(j), 0.0f));
    }
  }
  auto v = [n](int i, int j) {
    return PolyMesh::VertexHandle(j * (n + 1) + i);
  };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      mesh.add_face(v(i, j), v(i + 1, j), v(i + 1, j + 1));
      mesh.add_face(v(i, j), v(i + 1, j + 1), v(i, j + 1));
    }
  }
  return mesh;
}

// Mean curvature within 2% of 1/R at every vertex away from the poles (the
// median within 0.5%), and Gaussian within 3% of 1/R^2 (median 1%).
void expectSphereCurvature(double radius) {
  const PolyMesh sphere = makeSphere(128, 64, radius);
  const ErrorStats mean =
      relativeErrors(sphere, qv::computeMeanCurvature(sphere), 1.0 / radius, awayFromPoles(radius));
  const ErrorStats gauss = relativeErrors(sphere, qv::computeGaussianCurvature(sphere),
                                          1.0 / (radius * radius), awayFromPoles(radius));
  std::printf("R=%g: %zu vertices; mean-curvature error median %.3g%% max %.3g%%; "
              "gaussian-curvature error median %.3g%% max %.3g%%\n",
              radius, mean.count, 100 * mean.median, 100 * mean.max, 100 * gauss.median,
              100 * gauss.max);
  ASSERT_GT(mean.count, 5000u);
  EXPECT_LT(mean.median, 0.005);
  EXPECT_LT(mean.max, 0.02);
  EXPECT_LT(gauss.median, 0.01);
  EXPECT_LT(gauss.max, 0.03);
}

// The closest point of triangle abc to p (Ericson, Real-Time Collision
// Detection, 5.1.5): the brute-force reference for the distance field.
qv::Vec3 closestOnTriangle(const qv::Vec3& p, const qv::Vec3& a, const qv::Vec3& b,
                           const qv::Vec3& c) {
  using glm::dot;
  const qv::Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) {
    return a;
  }
  const qv::Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) {
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    return a + ab * (d1 / (d1 - d3));
  }
  const qv::Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) {
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    return a + ac * (d2 / (d2 - d6));
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

qv::Vec3 placed(const qv::Mat4& m, const PolyMesh::Point& p) {
  return qv::Vec3(m * qv::Vec4(p[0], p[1], p[2], 1.0));
}

bool bitwiseEqual(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

qv::Mat4 translation(double x, double y, double z) {
  qv::Mat4 m(1.0);
  m[3] = qv::Vec4(x, y, z, 1.0);
  return m;
}

qv::Mat4 scaling(double s) {
  qv::Mat4 m(1.0);
  m[0][0] = m[1][1] = m[2][2] = s;
  return m;
}

TEST(ComputedFields, NamesAreTheColorByNames) {
  const std::vector<std::string> expected = {"mean-curvature", "gaussian-curvature",
                                             "triangle-quality", "area", "distance"};
  EXPECT_EQ(qv::computedFieldNames(), expected);
  for (const auto& name : expected) {
    EXPECT_TRUE(qv::isComputedFieldName(name)) << name;
  }
  EXPECT_FALSE(qv::isComputedFieldName("Area"));
  EXPECT_FALSE(qv::isComputedFieldName("curvature"));
  EXPECT_FALSE(qv::isComputedFieldName(""));
}

TEST(ComputedFields, FieldsAreNamedAndAssociated) {
  const PolyMesh cube = qvtest::makeCube();
  const FieldArray mean = qv::computeMeanCurvature(cube);
  EXPECT_EQ(mean.name, "mean-curvature");
  EXPECT_EQ(mean.association, qv::FieldAssociation::Point);
  EXPECT_EQ(mean.tuples(), cube.n_vertices());
  const FieldArray gauss = qv::computeGaussianCurvature(cube);
  EXPECT_EQ(gauss.name, "gaussian-curvature");
  EXPECT_EQ(gauss.tuples(), cube.n_vertices());
  const FieldArray quality = qv::computeTriangleQuality(cube);
  EXPECT_EQ(quality.name, "triangle-quality");
  EXPECT_EQ(quality.association, qv::FieldAssociation::Cell);
  EXPECT_EQ(quality.tuples(), cube.n_faces());
  const FieldArray area = qv::computeFaceArea(cube);
  EXPECT_EQ(area.name, "area");
  EXPECT_EQ(area.association, qv::FieldAssociation::Cell);
  const FieldArray distance = qv::computeDistance(cube, qv::Mat4(1.0), cube, qv::Mat4(1.0));
  EXPECT_EQ(distance.name, "distance");
  EXPECT_EQ(distance.association, qv::FieldAssociation::Point);
  EXPECT_EQ(distance.tuples(), cube.n_vertices());
}

TEST(ComputedFields, SphereRadiusHalfCurvature) {
  expectSphereCurvature(0.5);
}
TEST(ComputedFields, SphereRadiusOneCurvature) {
  expectSphereCurvature(1.0);
}
TEST(ComputedFields, SphereRadiusThreeCurvature) {
  expectSphereCurvature(3.0);
}

TEST(ComputedFields, MeanCurvatureSignFlipsWithReversedFaces) {
  const PolyMesh sphere = makeSphere(64, 32, 1.0);
  const PolyMesh inward = reversedCopy(sphere);
  const FieldArray out = qv::computeMeanCurvature(sphere);
  const FieldArray in = qv::computeMeanCurvature(inward);
  const FieldArray gaussOut = qv::computeGaussianCurvature(sphere);
  const FieldArray gaussIn = qv::computeGaussianCurvature(inward);
  for (std::size_t i = 0; i < sphere.n_vertices(); ++i) {
    ASSERT_GT(out.values[i], 0.0) << i;
    ASSERT_LT(in.values[i], 0.0) << i;
    EXPECT_NEAR(in.values[i], -out.values[i], 1e-12 * out.values[i]) << i;
    // The Gaussian curvature does not depend on the orientation (up to the
    // order the angles are added in).
    EXPECT_NEAR(gaussIn.values[i], gaussOut.values[i], 1e-10 * gaussOut.values[i]) << i;
  }
}

TEST(ComputedFields, OpenCylinderBoundaryIsNaNInteriorIsHalfInverseRadius) {
  const double r = 0.8;
  const PolyMesh cylinder = outwardFromZAxis(qvtest::makeOpenCylinder(96, 40, r, 3.0));
  const FieldArray mean = qv::computeMeanCurvature(cylinder);
  const FieldArray gauss = qv::computeGaussianCurvature(cylinder);
  std::size_t boundary = 0;
  double maxError = 0.0, maxGauss = 0.0;
  for (auto vh : cylinder.vertices()) {
    const auto i = static_cast<std::size_t>(vh.idx());
    if (cylinder.is_boundary(vh)) {
      ++boundary;
      EXPECT_TRUE(std::isnan(mean.values[i])) << i;
      EXPECT_TRUE(std::isnan(gauss.values[i])) << i;
    } else {
      ASSERT_TRUE(std::isfinite(mean.values[i])) << i;
      maxError = std::max(maxError, std::abs(mean.values[i] * 2.0 * r - 1.0));
      maxGauss = std::max(maxGauss, std::abs(gauss.values[i]));
    }
  }
  std::printf("cylinder r=%g: mean-curvature max error %.3g%%, max |K| %.3g\n", r, 100 * maxError,
              maxGauss);
  EXPECT_EQ(boundary, 2u * 96u);
  EXPECT_LT(maxError, 0.02); // H = 1/(2r) within 2%
  EXPECT_LT(maxGauss, 1e-3); // K = 0 (1/r^2 = 1.56)
}

TEST(ComputedFields, PlaneHasNoCurvature) {
  const PolyMesh plane = planeGrid(20, 0.1f);
  const FieldArray mean = qv::computeMeanCurvature(plane);
  const FieldArray gauss = qv::computeGaussianCurvature(plane);
  for (auto vh : plane.vertices()) {
    const auto i = static_cast<std::size_t>(vh.idx());
    if (plane.is_boundary(vh)) {
      EXPECT_TRUE(std::isnan(mean.values[i]));
      EXPECT_TRUE(std::isnan(gauss.values[i]));
    } else {
      EXPECT_NEAR(mean.values[i], 0.0, 1e-9) << i;
      EXPECT_NEAR(gauss.values[i], 0.0, 1e-9) << i;
    }
  }
}

TEST(ComputedFields, TorusCurvatureChangesSign) {
  // H = (R + 2r cos v) / (2r (R + r cos v)), K = cos v / (r (R + r cos v));
  // outer equator v = 0, inner equator v = pi (a saddle: K < 0).
  const double R = 2.0, r = 0.5;
  const PolyMesh torus = outwardFromZAxis(qvtest::makeTorus(256, 64, R, r));
  const FieldArray mean = qv::computeMeanCurvature(torus);
  const FieldArray gauss = qv::computeGaussianCurvature(torus);
  std::size_t checked = 0;
  for (auto vh : torus.vertices()) {
    const auto p = torus.point(vh);
    const double rho = std::hypot(double(p[0]), double(p[1]));
    if (std::abs(p[2]) > 1e-6) {
      continue; // only the two equators
    }
    const double c = rho > R ? 1.0 : -1.0;
    const double h = (R + 2.0 * r * c) / (2.0 * r * (R + r * c));
    const double k = c / (r * (R + r * c));
    const auto i = static_cast<std::size_t>(vh.idx());
    EXPECT_NEAR(mean.values[i], h, 0.02 * std::abs(h)) << "rho " << rho;
    EXPECT_NEAR(gauss.values[i], k, 0.03 * std::abs(k)) << "rho " << rho;
    ++checked;
  }
  EXPECT_EQ(checked, 2u * 256u);
}

TEST(ComputedFields, IsolatedVertexIsNaN) {
  PolyMesh sphere = makeSphere(32, 16, 1.0);
  const auto lonely = sphere.add_vertex(PolyMesh::Point(5, 5, 5));
  const FieldArray mean = qv::computeMeanCurvature(sphere);
  const FieldArray gauss = qv::computeGaussianCurvature(sphere);
  EXPECT_TRUE(std::isnan(mean.values[static_cast<std::size_t>(lonely.idx())]));
  EXPECT_TRUE(std::isnan(gauss.values[static_cast<std::size_t>(lonely.idx())]));
  EXPECT_GT(mean.values[0], 0.0);
}

TEST(ComputedFields, DegenerateTriangleLeavesNeighboursFinite) {
  // In a flat grid (spacing 2), move vertex b = (i+1, j) onto the midpoint of
  // the diagonal a-d of the cell left of it: triangle (a, b, d) has zero area.
  PolyMesh plane = planeGrid(8, 2.0f);
  const int n = 8, i = 3, j = 4;
  const PolyMesh::VertexHandle b(j * (n + 1) + i + 1);
  plane.set_point(b, PolyMesh::Point(2.0f * i + 1.0f, 2.0f * j + 1.0f, 0.0f));
  const FieldArray mean = qv::computeMeanCurvature(plane);
  const FieldArray gauss = qv::computeGaussianCurvature(plane);
  for (auto vh : plane.vertices()) {
    const auto k = static_cast<std::size_t>(vh.idx());
    if (!plane.is_boundary(vh)) {
      EXPECT_TRUE(std::isfinite(mean.values[k])) << k;
      EXPECT_TRUE(std::isfinite(gauss.values[k])) << k;
      // Still a plane: the angles around every vertex add up to 2 pi, the
      // collapsed triangle's pi at b included.
      EXPECT_NEAR(gauss.values[k], 0.0, 1e-9) << k;
    }
  }
  const FieldArray quality = qv::computeTriangleQuality(plane);
  EXPECT_EQ(*std::min_element(quality.values.begin(), quality.values.end()), 0.0);
}

TEST(ComputedFields, CurvatureIsDeterministicForAnyThreadCount) {
  const PolyMesh torus = qvtest::makeTorus(300, 200, 2.0, 0.7);
  for (auto kind : {qv::compute::Curvature::Mean, qv::compute::Curvature::Gaussian}) {
    const FieldArray one = qv::compute::curvatureField(torus, kind, 1);
    EXPECT_TRUE(bitwiseEqual(one.values, qv::compute::curvatureField(torus, kind, 1).values));
    for (int threads : {2, 3, 7}) {
      EXPECT_TRUE(
          bitwiseEqual(one.values, qv::compute::curvatureField(torus, kind, threads).values))
          << threads << " threads";
    }
  }
  const FieldArray first = qv::computeMeanCurvature(torus);
  EXPECT_TRUE(bitwiseEqual(first.values, qv::computeMeanCurvature(torus).values));
  const FieldArray quality = qv::computeTriangleQuality(torus);
  EXPECT_TRUE(bitwiseEqual(quality.values, qv::computeTriangleQuality(torus).values));
}

TEST(ComputedFields, EquilateralTriangleQualityIsOne) {
  // Sides all sqrt(2), exactly representable corners.
  const PolyMesh t = triangle({1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  EXPECT_NEAR(qv::computeTriangleQuality(t).values[0], 1.0, 1e-12);
  const float h = static_cast<float>(std::sqrt(3.0) / 2.0);
  const PolyMesh flat = triangle({0, 0, 0}, {1, 0, 0}, {0.5f, h, 0});
  EXPECT_NEAR(qv::computeTriangleQuality(flat).values[0], 1.0, 1e-12);
}

TEST(ComputedFields, CollinearTriangleQualityIsZero) {
  EXPECT_EQ(qv::computeTriangleQuality(triangle({0, 0, 0}, {1, 1, 1}, {3, 3, 3})).values[0], 0.0);
  EXPECT_EQ(qv::computeTriangleQuality(triangle({0, 0, 0}, {1, 0, 0}, {1, 0, 0})).values[0], 0.0);
}

TEST(ComputedFields, RightIsoscelesTriangleQuality) {
  const double expected = 2.0 * (std::sqrt(2.0) - 1.0); // 0.8284
  EXPECT_NEAR(qv::computeTriangleQuality(triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0})).values[0],
              expected, 1e-12);
  // A unit square is two such fan triangles: its quality is theirs.
  const PolyMesh cube = qvtest::makeCube();
  for (double q : qv::computeTriangleQuality(cube).values) {
    EXPECT_NEAR(q, expected, 1e-12);
  }
}

TEST(ComputedFields, PolygonQualityIsItsWorstFanTriangle) {
  // A 4 x 1 rectangle: fan triangles are both right triangles with legs 4, 1.
  PolyMesh mesh;
  std::vector<PolyMesh::VertexHandle> vs;
  for (auto p : {PolyMesh::Point(0, 0, 0), PolyMesh::Point(4, 0, 0), PolyMesh::Point(4, 1, 0),
                 PolyMesh::Point(0, 1, 0)}) {
    vs.push_back(mesh.add_vertex(p));
  }
  mesh.add_face(vs);
  const double a = 4.0, b = 1.0, c = std::sqrt(17.0);
  const double expected = (b + c - a) * (c + a - b) * (a + b - c) / (a * b * c);
  EXPECT_NEAR(qv::computeTriangleQuality(mesh).values[0], expected, 1e-12);
}

TEST(ComputedFields, FaceAreas) {
  for (double area : qv::computeFaceArea(qvtest::makeCube()).values) {
    EXPECT_DOUBLE_EQ(area, 1.0);
  }
  EXPECT_DOUBLE_EQ(qv::computeFaceArea(triangle({0, 0, 0}, {2, 0, 0}, {0, 3, 0})).values[0], 3.0);
  EXPECT_DOUBLE_EQ(qv::computeFaceArea(triangle({1, 1, 1}, {1, 1, 1}, {2, 2, 2})).values[0], 0.0);
  // A regular hexagon of side 1: 3 sqrt(3) / 2.
  PolyMesh hexagon;
  std::vector<PolyMesh::VertexHandle> vs;
  for (int k = 0; k < 6; ++k) {
    const double a = qv::kPi * k / 3.0;
    vs.push_back(hexagon.add_vertex(
        PolyMesh::Point(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 0.0f)));
  }
  hexagon.add_face(vs);
  EXPECT_NEAR(qv::computeFaceArea(hexagon).values[0], 1.5 * std::sqrt(3.0), 1e-6);
  // The sphere's faces add up to (a little under) 4 pi R^2.
  const FieldArray sphere = qv::computeFaceArea(makeSphere(128, 64, 2.0));
  double total = 0.0;
  for (double area : sphere.values) {
    total += area;
  }
  EXPECT_NEAR(total, 4.0 * qv::kPi * 4.0, 0.002 * 4.0 * qv::kPi * 4.0);
  EXPECT_LT(total, 4.0 * qv::kPi * 4.0);
}

TEST(ComputedFields, DistanceBetweenConcentricSpheres) {
  const PolyMesh inner = makeSphere(128, 64, 1.0);
  const PolyMesh outer = makeSphere(128, 64, 1.5);
  // Within 1% of 0.5: the outer sphere's flat faces are inside its sphere by
  // at most their sagitta.
  auto expectHalf = [&](const qv::Mat4& a, const qv::Mat4& b, const char* what) {
    const FieldArray d = qv::computeDistance(inner, a, outer, b);
    ASSERT_EQ(d.tuples(), inner.n_vertices());
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (double v : d.values) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    std::printf("distance (%s): %.6f .. %.6f\n", what, lo, hi);
    EXPECT_GT(lo, 0.495) << what;
    EXPECT_LT(hi, 0.505) << what;
  };
  expectHalf(qv::Mat4(1.0), qv::Mat4(1.0), "identity");
  expectHalf(translation(3, -2, 7), translation(3, -2, 7), "both translated");
  // Both moved by x + 0.25, the outer one through a scale and back.
  expectHalf(translation(0.25, 0, 0), scaling(2.0 / 3.0) * translation(0.375, 0, 0) * scaling(1.5),
             "scaled and translated");
}

TEST(ComputedFields, DistanceFollowsTheMatrices) {
  // The inner sphere moved far out along x: each vertex p is ||p + t| - 1.5|
  // from the outer sphere (up to the tessellation, 1% of 1.5).
  const PolyMesh inner = makeSphere(64, 32, 1.0);
  const PolyMesh outer = makeSphere(128, 64, 1.5);
  const qv::Vec3 t(10, 0, 0);
  const FieldArray d = qv::computeDistance(inner, translation(t.x, t.y, t.z), outer, qv::Mat4(1.0));
  for (auto vh : inner.vertices()) {
    const auto p = inner.point(vh);
    const qv::Vec3 world = qv::Vec3(p[0], p[1], p[2]) + t;
    const double expected = std::abs(glm::length(world) - 1.5);
    EXPECT_NEAR(d.values[static_cast<std::size_t>(vh.idx())], expected, 0.015) << vh.idx();
  }
}

TEST(ComputedFields, DistanceMatchesBruteForce) {
  // A torus turned and moved through a sphere of quads: every vertex near,
  // inside or far from the surface, against every fan triangle by hand.
  const PolyMesh from = qvtest::makeTorus(24, 12, 0.9, 0.3);
  const PolyMesh to = makeSphere(32, 16, 1.0);
  const qv::Mat4 fromMatrix =
      translation(0.4, -0.2, 0.3) *
      glm::mat4_cast(glm::angleAxis(0.7, glm::normalize(qv::Vec3(1, 2, 3))));
  const qv::Mat4 toMatrix = translation(0.1, 0.0, -0.1) * scaling(1.2);
  const FieldArray d = qv::computeDistance(from, fromMatrix, to, toMatrix);
  double worst = 0.0;
  for (auto vh : from.vertices()) {
    const qv::Vec3 p = placed(fromMatrix, from.point(vh));
    double best = HUGE_VAL;
    for (auto fh : to.faces()) {
      std::vector<qv::Vec3> corners;
      for (auto v : to.fv_range(fh)) {
        corners.push_back(placed(toMatrix, to.point(v)));
      }
      for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
        const qv::Vec3 q = closestOnTriangle(p, corners[0], corners[k], corners[k + 1]);
        best = std::min(best, glm::length(p - q));
      }
    }
    worst = std::max(worst, std::abs(d.values[static_cast<std::size_t>(vh.idx())] - best));
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(ComputedFields, DistanceIsTheSameForAnyThreadCount) {
  const PolyMesh from = makeSphere(96, 48, 1.0);
  const PolyMesh to = qvtest::makeTorus(64, 32, 1.0, 0.4);
  const qv::Mat4 m = translation(0.2, 0.1, 0.0);
  const FieldArray one = qv::compute::distanceField(from, m, to, qv::Mat4(1.0), 1);
  for (int threads : {2, 3}) {
    EXPECT_TRUE(bitwiseEqual(
        one.values, qv::compute::distanceField(from, m, to, qv::Mat4(1.0), threads).values))
        << threads << " threads";
  }
}

TEST(ComputedFields, DistanceToMeshWithoutFacesThrows) {
  PolyMesh cloud;
  cloud.add_vertex(PolyMesh::Point(0, 0, 0));
  cloud.add_vertex(PolyMesh::Point(1, 0, 0));
  const PolyMesh cube = qvtest::makeCube();
  EXPECT_THROW(qv::computeDistance(cube, qv::Mat4(1.0), cloud, qv::Mat4(1.0)),
               std::invalid_argument);
  EXPECT_THROW(qv::computeDistance(cube, qv::Mat4(1.0), PolyMesh(), qv::Mat4(1.0)),
               std::invalid_argument);
  // From a cloud to a surface is fine: a vertex needs no face.
  const FieldArray d = qv::computeDistance(cloud, qv::Mat4(1.0), cube, qv::Mat4(1.0));
  EXPECT_NEAR(d.values[0], 0.0, 1e-12);
  EXPECT_NEAR(d.values[1], 0.0, 1e-12);
}

} // namespace
