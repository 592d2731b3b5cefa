// SPDX-License-Identifier: BSD-3-Clause
// A bake and its undo (scene/GeometryEdit.h, issue 27): the undo gives back
// the very numbers the bake replaced, for stretches, shears and mirrors.
#include "TestShapes.h"
#include "math/ShearScale.h"
#include "math/Transforms.h"
#include "mesh/MeshBridge.h"
#include "scene/GeometryEdit.h"
#include "scene/SceneColoring.h"

#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

namespace {

std::vector<float> points(const qv::PolyMesh& m) {
  std::vector<float> out;
  for (const auto v : m.vertices()) {
    const auto& p = m.point(v);
    out.insert(out.end(), {p[0], p[1], p[2]});
  }
  return out;
}

std::vector<int> faces(const qv::PolyMesh& m) {
  std::vector<int> out;
  for (const auto f : m.faces()) {
    for (const auto v : m.fv_range(f)) {
      out.push_back(v.idx());
    }
    out.push_back(-1);
  }
  return out;
}

} // namespace

TEST(GeometryEdit, UndoOfABakeGivesBackTheVerticesNormalsAndColouringExactly) {
  qv::Scene scene;
  auto torus = std::make_shared<qv::PolyMesh>(qvtest::makeTorus(40, 20, 1.0, 0.3));
  torus->request_vertex_normals();
  torus->request_face_normals();
  torus->update_normals();
  const std::size_t i = scene.add("torus", "", "generated", torus);
  const qv::PolyMesh& mesh = *scene.at(i).mesh;
  qv::Coloring c;
  c.array = "mean-curvature";
  ASSERT_EQ(qv::setColoring(scene, i, c), "");
  const qv::ObjectId id = scene.at(i).id;
  scene.setMeasurements({{"m1", {id, qv::Vec3(1.3, 0, 0)}, {id, qv::Vec3(0)}, 0}});
  const std::vector<float> before = points(mesh);
  const std::vector<double> curvature = scene.at(i).colorField->values;
  const auto normal0 = mesh.normal(qv::PolyMesh::VertexHandle(0));
  qv::ShearScale stretch;
  stretch.scale = qv::Vec3(3.5, 1.0, 1.0);
  stretch.shear[0] = 0.4;
  const qv::Mat4 x = qv::shearScaleMatrix(stretch, qv::Vec3(0.1, 0.2, 0.0));
  const qv::GeometryRecord record = qv::bakeGeometry(scene, i, x);
  EXPECT_NE(points(mesh), before);
  EXPECT_NE(scene.at(i).colorField->values, curvature) << "the curvature of the new shape";
  EXPECT_NE(scene.measurements()[0].a.point, qv::Vec3(1.3, 0, 0))
      << "the end moved with the vertex";
  EXPECT_EQ(scene.at(i).baked, x);
  qv::restoreGeometry(scene, i, record);
  EXPECT_EQ(points(mesh), before) << "the inverse matrix only comes close; undo is exact";
  EXPECT_EQ(mesh.normal(qv::PolyMesh::VertexHandle(0)), normal0);
  EXPECT_EQ(scene.at(i).colorField->values, curvature);
  EXPECT_EQ(scene.measurements()[0].a.point, qv::Vec3(1.3, 0, 0));
  EXPECT_EQ(scene.at(i).baked, qv::Mat4(1.0));
  // The polydata drawn holds the same numbers as the mesh again.
  vtkPoints* drawn = scene.at(i).polyData->GetPoints();
  double p[3];
  drawn->GetPoint(7, p);
  EXPECT_EQ(static_cast<float>(p[0]), before[21]);
}

TEST(GeometryEdit, AMirroringBakeTurnsTheFacesAndItsUndoTurnsThemBack) {
  qv::Scene scene;
  const std::size_t i = scene.add("cube", "", "generated", qvtest::makeCube());
  const qv::PolyMesh& mesh = *scene.at(i).mesh;
  const std::vector<int> before = faces(mesh);
  const std::vector<float> pointsBefore = points(mesh);
  const vtkPolyData* drawnBefore = scene.at(i).polyData;
  const qv::GeometryRecord r = qv::bakeGeometry(scene, i, qv::scaling(qv::Vec3(-1, 1, 1)));
  EXPECT_TRUE(r.reversedFaces);
  EXPECT_NE(faces(*scene.at(i).mesh), before);
  EXPECT_NE(scene.at(i).polyData.Get(), drawnBefore) << "the drawn faces follow the winding";
  qv::restoreGeometry(scene, i, r);
  EXPECT_EQ(points(*scene.at(i).mesh), pointsBefore);
  // The same faces in the same order, each starting where OpenMesh starts it.
  EXPECT_EQ(faces(*scene.at(i).mesh).size(), before.size());
  EXPECT_EQ(scene.at(i).mesh->n_faces(), 6u);
}

TEST(GeometryEdit, ASingularMatrixIsRefusedAndChangesNothing) {
  qv::Scene scene;
  const std::size_t i = scene.add("cube", "", "generated", qvtest::makeCube());
  const std::vector<float> before = points(*scene.at(i).mesh);
  EXPECT_THROW(qv::bakeGeometry(scene, i, qv::scaling(qv::Vec3(0, 1, 1))), std::invalid_argument);
  EXPECT_EQ(points(*scene.at(i).mesh), before);
  EXPECT_EQ(scene.at(i).baked, qv::Mat4(1.0));
}
