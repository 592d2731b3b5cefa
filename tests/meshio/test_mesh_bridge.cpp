// SPDX-License-Identifier: BSD-3-Clause
// qv::toPolyData(PolyMesh): its connectivity against OpenMesh's own face
// circulator, for the two-halves triangle path and the polygon path it falls
// back to (a quad in either half, a deleted face), and the copied attributes.
#include "MeshFiles.h"
#include "TestShapes.h"
#include "mesh/MeshBridge.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>
#include <vector>

namespace {

using qv::PolyMesh;

// Each cell's point ids, as qvtest::faceVertexLists gives a mesh's faces.
std::vector<std::vector<int>> cellsOf(vtkPolyData* pd) {
  std::vector<std::vector<int>> faces;
  auto ids = vtkSmartPointer<vtkIdList>::New();
  vtkCellArray* polys = pd->GetPolys();
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c) {
    polys->GetCellAtId(c, ids);
    faces.emplace_back(ids->begin(), ids->end());
  }
  return faces;
}

PolyMesh triangulatedTorus() {
  PolyMesh mesh = qvtest::makeTorus(40, 24, 2.0, 0.5);
  mesh.triangulate();
  return mesh;
}

// A copy of `tris` (all triangles) with one quad added at the end, or first.
PolyMesh withQuad(const PolyMesh& tris, bool quadFirst) {
  PolyMesh mesh;
  std::vector<PolyMesh::VertexHandle> v;
  for (const auto vh : tris.vertices()) {
    v.push_back(mesh.add_vertex(tris.point(vh)));
  }
  const PolyMesh::VertexHandle q[4] = {mesh.add_vertex({10, 0, 0}), mesh.add_vertex({11, 0, 0}),
                                       mesh.add_vertex({11, 1, 0}), mesh.add_vertex({10, 1, 0})};
  if (quadFirst) {
    mesh.add_face({q[0], q[1], q[2], q[3]});
  }
  for (const auto fh : tris.faces()) {
    std::vector<PolyMesh::VertexHandle> corners;
    for (const auto vh : tris.fv_range(fh)) {
      corners.push_back(v[static_cast<std::size_t>(vh.idx())]);
    }
    mesh.add_face(corners);
  }
  if (!quadFirst) {
    mesh.add_face({q[0], q[1], q[2], q[3]});
  }
  return mesh;
}

TEST(MeshBridge, TrianglesComeOutInTheCirculatorsOrder) {
  const PolyMesh mesh = triangulatedTorus();
  auto pd = qv::toPolyData(mesh);
  ASSERT_EQ(pd->GetNumberOfPolys(), static_cast<vtkIdType>(mesh.n_faces()));
  EXPECT_EQ(cellsOf(pd), qvtest::faceVertexLists(mesh));
  EXPECT_EQ(pd->GetPolys()->GetNumberOfConnectivityIds(), 3 * pd->GetNumberOfPolys());
}

TEST(MeshBridge, AQuadInEitherHalfFallsBackToPolygons) {
  const PolyMesh tris = triangulatedTorus();
  for (const bool quadFirst : {true, false}) {
    const PolyMesh mesh = withQuad(tris, quadFirst);
    auto pd = qv::toPolyData(mesh);
    EXPECT_EQ(cellsOf(pd), qvtest::faceVertexLists(mesh))
        << (quadFirst ? "quad first" : "quad last");
    EXPECT_EQ(pd->GetPolys()->GetNumberOfConnectivityIds(),
              static_cast<vtkIdType>(3 * tris.n_faces() + 4));
  }
  const PolyMesh sphere = qvtest::makeSphere(16, 12, 1.0); // pole triangles, quads
  EXPECT_EQ(cellsOf(qv::toPolyData(sphere)), qvtest::faceVertexLists(sphere));
}

TEST(MeshBridge, DeletedFacesAreLeftOut) {
  PolyMesh mesh = triangulatedTorus();
  mesh.request_face_status();
  mesh.request_edge_status();
  mesh.request_vertex_status();
  const std::size_t all = mesh.n_faces();
  mesh.delete_face(PolyMesh::FaceHandle(static_cast<int>(all / 2 + 3)), false);
  mesh.delete_face(PolyMesh::FaceHandle(7), false);
  auto pd = qv::toPolyData(mesh); // no garbage collection: the faces are only marked
  EXPECT_EQ(pd->GetNumberOfPolys(), static_cast<vtkIdType>(all - 2));
  EXPECT_EQ(cellsOf(pd), qvtest::faceVertexLists(mesh));
}

TEST(MeshBridge, PointsNormalsAndColoursAreCopied) {
  PolyMesh mesh = triangulatedTorus();
  mesh.request_vertex_colors();
  for (const auto vh : mesh.vertices()) {
    const auto i = static_cast<unsigned char>(vh.idx() % 251);
    mesh.set_color(vh, PolyMesh::Color(i, static_cast<unsigned char>(255 - i), 7));
  }
  qv::computeNormals(mesh);
  auto pd = qv::toPolyData(mesh);
  ASSERT_EQ(pd->GetNumberOfPoints(), static_cast<vtkIdType>(mesh.n_vertices()));
  vtkDataArray* normals = pd->GetPointData()->GetNormals();
  auto* colors = vtkUnsignedCharArray::SafeDownCast(pd->GetPointData()->GetScalars());
  ASSERT_NE(normals, nullptr);
  ASSERT_NE(colors, nullptr);
  for (const auto vh : mesh.vertices()) {
    const auto id = static_cast<vtkIdType>(vh.idx());
    double p[3], n[3];
    pd->GetPoint(id, p);
    normals->GetTuple(id, n);
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(static_cast<float>(p[k]), mesh.point(vh)[k]);
      ASSERT_EQ(static_cast<float>(n[k]), mesh.normal(vh)[k]);
      ASSERT_EQ(colors->GetValue(3 * id + k), mesh.color(vh)[k]);
    }
  }
}

TEST(MeshBridge, AnEmptyMeshGivesAnEmptyPolyData) {
  const PolyMesh mesh;
  auto pd = qv::toPolyData(mesh);
  EXPECT_EQ(pd->GetNumberOfPoints(), 0);
  EXPECT_EQ(pd->GetNumberOfPolys(), 0);
}

} // namespace
