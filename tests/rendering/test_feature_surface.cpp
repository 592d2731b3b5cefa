// SPDX-License-Identifier: BSD-3-Clause
// A view's copy of a surface with normals split at the feature angle
// (rendering/FeatureSurface.h): the copies carry the points and arrays of
// the vertices they repeat, faces keep their ids, and a view draws a box's
// faces flat and fandisk's creases sharp (issue 30).
#include "FeatureSurface.h"
#include "mesh/MeshBridge.h"
#include "meshio/MeshLoader.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>
#include <gtest/gtest.h>

namespace {

// A pyramid: a square base (one quad) and four triangles, with a point array.
vtkSmartPointer<vtkPolyData> pyramid() {
  auto p = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToFloat();
  const double xyz[5][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
  for (const auto& q : xyz) {
    pts->InsertNextPoint(q);
  }
  p->SetPoints(pts);
  vtkNew<vtkCellArray> polys;
  const vtkIdType base[4] = {0, 3, 2, 1};
  polys->InsertNextCell(4, base);
  const vtkIdType sides[4][3] = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  for (const auto& t : sides) {
    polys->InsertNextCell(3, t);
  }
  p->SetPolys(polys);
  vtkNew<vtkFloatArray> heat;
  heat->SetName("heat");
  for (int i = 0; i < 5; ++i) {
    heat->InsertNextValue(10.0f * float(i));
  }
  p->GetPointData()->AddArray(heat);
  return p;
}

// The surface as an object's (its normals the file's or not).
bool update(qv::FeatureSurface& f, vtkPolyData* surface, double angle, bool fileNormals,
            bool background) {
  qv::SceneObject o;
  o.polyData = surface;
  o.normalsFromFile = fileNormals;
  return f.update(o, angle, background);
}

} // namespace

TEST(FeatureSurface, CopiesCarryTheirVertexsPointAndArrays) {
  vtkSmartPointer<vtkPolyData> source = pyramid();
  qv::FeatureSurface f;
  EXPECT_TRUE(update(f, source, 30.0, false, false));
  vtkPolyData* s = f.surface();
  // Base corners: 3 fans (2 copies each); apex: 4 fans (3 copies).
  ASSERT_EQ(f.copies().size(), 11u);
  ASSERT_EQ(s->GetNumberOfPoints(), 16);
  ASSERT_EQ(s->GetNumberOfPolys(), 5);
  vtkDataArray* heat = s->GetPointData()->GetArray("heat");
  ASSERT_NE(heat, nullptr);
  ASSERT_EQ(heat->GetNumberOfTuples(), 16);
  for (vtkIdType id = 0; id < 16; ++id) {
    const vtkIdType v = f.sourcePoint(id);
    ASSERT_LT(v, 5);
    double a[3], b[3];
    s->GetPoint(id, a);
    source->GetPoint(v, b);
    EXPECT_EQ(a[0], b[0]);
    EXPECT_EQ(a[1], b[1]);
    EXPECT_EQ(a[2], b[2]);
    EXPECT_EQ(heat->GetComponent(id, 0), 10.0 * double(v)) << id;
  }
  // Each face keeps its corners (as vertices) and every corner's normal is
  // the face's own: flat faces draw flat.
  vtkDataArray* normals = s->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  ASSERT_EQ(normals->GetNumberOfTuples(), 16);
  vtkNew<vtkIdList> ours, theirs;
  for (vtkIdType c = 0; c < 5; ++c) {
    s->GetCellPoints(c, ours);
    source->GetCellPoints(c, theirs);
    ASSERT_EQ(ours->GetNumberOfIds(), theirs->GetNumberOfIds());
    double n0[3];
    normals->GetTuple(ours->GetId(0), n0);
    for (vtkIdType k = 0; k < ours->GetNumberOfIds(); ++k) {
      EXPECT_EQ(f.sourcePoint(ours->GetId(k)), theirs->GetId(k)) << "cell " << c;
      double n[3];
      normals->GetTuple(ours->GetId(k), n);
      EXPECT_NEAR(std::hypot(n[0] - n0[0], n[1] - n0[1], n[2] - n0[2]), 0.0, 1e-6);
    }
  }
  // Unchanged source and angle: nothing made again.
  EXPECT_FALSE(update(f, source, 30.0, false, false));
}

TEST(FeatureSurface, TheFilesNormalsAndTheSmoothAngleDrawTheSceneAsItIs) {
  vtkSmartPointer<vtkPolyData> source = pyramid();
  qv::FeatureSurface f;
  update(f, source, 30.0, true, false);
  EXPECT_EQ(f.surface()->GetNumberOfPoints(), 5) << "normals a file brings are kept";
  EXPECT_EQ(f.surface()->GetPolys(), source->GetPolys());
  EXPECT_TRUE(update(f, source, 180.0, false, false));
  EXPECT_EQ(f.surface()->GetNumberOfPoints(), 5) << "180 degrees: smooth";
  EXPECT_TRUE(update(f, source, 30.0, false, false));
  EXPECT_EQ(f.surface()->GetNumberOfPoints(), 16);
  source->GetPoints()->SetPoint(4, 0.5, 0.5, 0.01); // a flattened apex
  source->Modified();
  EXPECT_TRUE(update(f, source, 30.0, false, false)) << "a moved point is split again";
  // The sides are nearly flat now: each base corner is the base and one fan.
  EXPECT_EQ(f.copies().size(), 4u);
}

TEST(FeatureSurface, ABigSurfaceSplitsOnAWorkerAndIsDrawnSmoothUntilThen) {
  // A folded strip of 2 x 120k triangles: above the background size.
  auto strip = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToFloat();
  const int n = 60'000;
  for (int i = 0; i <= n; ++i) {
    const double x = double(i) / n;
    pts->InsertNextPoint(x, 0, 0);
    pts->InsertNextPoint(x, 1, 0);
    pts->InsertNextPoint(x, 1, 1); // a right angle along y = 1
  }
  strip->SetPoints(pts);
  vtkNew<vtkCellArray> polys;
  for (vtkIdType i = 0; i < n; ++i) {
    const vtkIdType a = 3 * i, b = 3 * (i + 1);
    for (int row = 0; row < 2; ++row) {
      const vtkIdType t1[3] = {a + row, b + row, b + row + 1};
      const vtkIdType t2[3] = {a + row, b + row + 1, a + row + 1};
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  }
  strip->SetPolys(polys);
  ASSERT_GE(strip->GetNumberOfPolys(), qv::FeatureSurface::kBackgroundFrom);
  qv::FeatureSurface f;
  update(f, strip, 30.0, false, true);
  EXPECT_TRUE(f.pending());
  EXPECT_EQ(f.surface()->GetNumberOfPoints(), strip->GetNumberOfPoints()) << "smooth meanwhile";
  while (!f.takeIfReady()) {
  }
  EXPECT_FALSE(f.pending());
  EXPECT_EQ(f.copies().size(), std::size_t(n + 1)) << "the crease's vertices, once each";
}
