// SPDX-License-Identifier: BSD-3-Clause
// Normals split at a feature angle (mesh/FeatureNormals.h, issue 30): flat
// faces flat, creases sharp, smooth surfaces untouched, and the same fans as
// VTK's own vtkPolyDataNormals on a real CAD part.
#include "PublicMeshes.h"
#include "math/MathTypes.h"
#include "mesh/FeatureNormals.h"
#include "mesh/MeshBridge.h"
#include "meshio/MeshLoader.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <gtest/gtest.h>
#include <set>
#include <vector>

namespace {

struct Tris {
  std::vector<float> points;
  std::vector<std::uint32_t> corners;
  std::size_t nv() const { return points.size() / 3; }
  qv::FaceCorners faces() const { return {corners.data(), nullptr, corners.size() / 3}; }
};

// A unit cube, 12 outward triangles.
Tris cube() {
  Tris t;
  t.points = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  t.corners = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
               2, 3, 7, 2, 7, 6, 1, 2, 6, 1, 6, 5, 0, 4, 7, 0, 7, 3};
  return t;
}

qv::Vec3 faceNormal(const Tris& t, std::size_t f) {
  auto p = [&](std::size_t k) {
    const std::uint32_t v = t.corners[3 * f + k];
    return qv::Vec3(t.points[3 * v], t.points[3 * v + 1], t.points[3 * v + 2]);
  };
  return glm::normalize(glm::cross(p(1) - p(0), p(2) - p(0)));
}

qv::Vec3 normalAt(const qv::FeatureSplit& s, std::uint32_t v) {
  return qv::Vec3(s.normals[3 * v], s.normals[3 * v + 1], s.normals[3 * v + 2]);
}

// A grid of n x n quads (as triangles) folded by `degrees` along its middle
// column: two flat halves meeting at a crease.
Tris foldedGrid(int n, double degrees) {
  Tris t;
  const double a = degrees * 3.14159265358979323846 / 180.0;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double x = double(i - n / 2) / n;
      const double y = double(j) / n;
      // Right of the crease, the half turns about the y axis.
      const double px = x <= 0 ? x : x * std::cos(a);
      const double pz = x <= 0 ? 0.0 : x * std::sin(a);
      t.points.insert(t.points.end(), {float(px), float(y), float(pz)});
    }
  }
  const auto id = [n](int i, int j) {
    return std::uint32_t(j * (n + 1) + i);
  };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      t.corners.insert(t.corners.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.corners.insert(t.corners.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return t;
}

} // namespace

TEST(FeatureNormals, ACubesFacesAreFlatAtTheDefaultAngle) {
  const Tris t = cube();
  const qv::FeatureSplit s =
      qv::splitAtFeatures(t.points.data(), t.nv(), t.faces(), qv::kDefaultFeatureAngle, true);
  // Each corner meets three faces at 90 degrees: three fans, two copies.
  EXPECT_EQ(s.copies.size(), 16u);
  ASSERT_EQ(s.normals.size(), 3 * (8 + s.copies.size()));
  ASSERT_EQ(s.corners.size(), t.corners.size());
  std::vector<int> uses(8 + s.copies.size(), 0);
  for (std::size_t f = 0; f < 12; ++f) {
    const qv::Vec3 n = faceNormal(t, f);
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = s.corners[3 * f + k];
      ++uses[v];
      // The copy is where the corner was.
      const std::uint32_t source = v < 8 ? v : s.copies[v - 8];
      EXPECT_EQ(source, t.corners[3 * f + k]);
      EXPECT_NEAR(glm::distance(normalAt(s, v), n), 0.0, 1e-6) << "face " << f << " corner " << k;
    }
  }
  EXPECT_EQ(std::count(uses.begin(), uses.end(), 0), 0) << "every vertex and copy is drawn";
  // The twelve edges of the box; the diagonals are between coplanar faces.
  EXPECT_EQ(s.edges.size(), 2 * 12u);
}

TEST(FeatureNormals, SmoothFromTheSmoothAngleAndAtAnglesAboveTheCreases) {
  const Tris t = cube();
  const qv::FlatNormals flat = qv::computeFlatNormals(t.points.data(), t.nv(), t.faces(), false);
  for (double angle : {180.0, 360.0, 100.0}) {
    const qv::FeatureSplit s =
        qv::splitAtFeatures(t.points.data(), t.nv(), t.faces(), angle, false);
    EXPECT_TRUE(s.copies.empty()) << angle;
    EXPECT_TRUE(s.corners.empty()) << angle;
    EXPECT_EQ(s.normals, flat.vertex) << "bit for bit the smooth normals at " << angle;
  }
  // Just below the crease's 90 degrees, it splits.
  EXPECT_EQ(qv::splitAtFeatures(t.points.data(), t.nv(), t.faces(), 89.0, false).copies.size(),
            16u);
}

TEST(FeatureNormals, AnOpenSheetHasOnlyBoundaryEdges) {
  Tris t;
  t.points = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  t.corners = {0, 1, 2, 0, 2, 3};
  const qv::FeatureSplit s = qv::splitAtFeatures(t.points.data(), 4, t.faces(), 30.0, true);
  EXPECT_TRUE(s.copies.empty());
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::size_t i = 0; i < s.edges.size(); i += 2) {
    edges.emplace(s.edges[i], s.edges[i + 1]);
  }
  const std::set<std::pair<std::uint32_t, std::uint32_t>> boundary{{0, 1}, {1, 2}, {2, 3}, {0, 3}};
  EXPECT_EQ(edges, boundary);
}

TEST(FeatureNormals, QuadsSplitAsTheirTriangles) {
  const Tris t = cube();
  // The cube as six quads, each the union of triangles 2f and 2f + 1.
  const std::vector<std::uint32_t> quads{0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4,
                                         2, 3, 7, 6, 1, 2, 6, 5, 0, 4, 7, 3};
  const std::vector<std::size_t> offsets{0, 4, 8, 12, 16, 20, 24};
  const qv::FeatureSplit s = qv::splitAtFeatures(
      t.points.data(), 8, qv::FaceCorners{quads.data(), offsets.data(), 6}, 30.0, true);
  EXPECT_EQ(s.copies.size(), 16u);
  EXPECT_EQ(s.edges.size(), 2 * 12u);
  for (std::size_t f = 0; f < 6; ++f) {
    const qv::Vec3 n = faceNormal(t, 2 * f);
    for (std::size_t k = offsets[f]; k < offsets[f + 1]; ++k) {
      EXPECT_NEAR(glm::distance(normalAt(s, s.corners[k]), n), 0.0, 1e-6) << "quad " << f;
    }
  }
}

TEST(FeatureNormals, ABigFoldSplitsOnlyItsCreaseInBothHalves) {
  // 401 x 401 vertices: above the size split over two threads.
  const int n = 400;
  const Tris t = foldedGrid(n, 60.0);
  const qv::FeatureSplit s = qv::splitAtFeatures(t.points.data(), t.nv(), t.faces(), 30.0, false);
  EXPECT_EQ(s.copies.size(), std::size_t(n + 1)) << "one copy per vertex of the crease";
  for (const std::uint32_t v : s.copies) {
    EXPECT_EQ(int(v % (n + 1)), n / 2) << "only the crease's column is copied";
  }
  const qv::FeatureSplit again =
      qv::splitAtFeatures(t.points.data(), t.nv(), t.faces(), 30.0, false);
  EXPECT_EQ(again.normals, s.normals);
  EXPECT_EQ(again.corners, s.corners);
  // Every corner's normal is its face's: both halves are flat.
  for (std::size_t f = 0; f < t.corners.size() / 3; f += 997) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(glm::distance(normalAt(s, s.corners[3 * f + k]), faceNormal(t, f)), 0.0, 1e-5);
    }
  }
  // Folded by less than the angle, nothing splits.
  const Tris gentle = foldedGrid(n, 20.0);
  EXPECT_TRUE(qv::splitAtFeatures(gentle.points.data(), gentle.nv(), gentle.faces(), 30.0, false)
                  .copies.empty());
}

TEST(FeatureNormals, FandisksFansAreVtkPolyDataNormals) {
  const auto file = qvtest::publicMeshDir() / "fandisk.obj";
  if (!std::filesystem::exists(file)) {
    GTEST_SKIP() << "no " << file << " (../shared is absent)";
  }
  const qv::LoadedMesh m = qv::loadMesh(file.string());
  vtkSmartPointer<vtkPolyData> poly = qv::toPolyData(*m.mesh);
  const auto nv = static_cast<std::size_t>(poly->GetNumberOfPoints());
  std::vector<float> points(3 * nv);
  for (std::size_t v = 0; v < nv; ++v) {
    double p[3];
    poly->GetPoint(static_cast<vtkIdType>(v), p);
    std::copy(p, p + 3, points.begin() + 3 * static_cast<std::ptrdiff_t>(v));
  }
  std::vector<std::uint32_t> corners;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c) {
    poly->GetCellPoints(c, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 3);
    for (vtkIdType k = 0; k < 3; ++k) {
      corners.push_back(static_cast<std::uint32_t>(ids->GetId(k)));
    }
  }
  const qv::FeatureSplit s = qv::splitAtFeatures(
      points.data(), nv, {corners.data(), nullptr, corners.size() / 3}, 30.0, false);
  ASSERT_FALSE(s.copies.empty()) << "fandisk has creases";

  vtkNew<vtkPolyDataNormals> vtk;
  vtk->SetInputData(poly);
  vtk->SplittingOn();
  vtk->SetFeatureAngle(30.0);
  vtk->ConsistencyOff();
  vtk->AutoOrientNormalsOff();
  vtk->Update();
  vtkPolyData* out = vtk->GetOutput();
  EXPECT_EQ(out->GetNumberOfPoints(), static_cast<vtkIdType>(nv + s.copies.size()));
  ASSERT_EQ(out->GetNumberOfCells(), poly->GetNumberOfCells());
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  std::size_t differ = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c) {
    out->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < 3; ++k) {
      double n[3];
      normals->GetTuple(ids->GetId(k), n);
      const qv::Vec3 ours = normalAt(s, s.corners[static_cast<std::size_t>(3 * c + k)]);
      differ += glm::distance(ours, qv::Vec3(n[0], n[1], n[2])) > 1e-4;
    }
  }
  EXPECT_EQ(differ, 0u) << "corners whose normal differs from vtkPolyDataNormals'";
}
