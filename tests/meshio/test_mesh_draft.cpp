// SPDX-License-Identifier: BSD-3-Clause
// Opening a file in two steps (issue 16): the draft's flat arrays draw what
// the OpenMesh mesh built from them draws, value for value, on generated
// meshes and on every public mesh saved as PLY and STL; a mesh the direct
// build refuses is drawn again from its mesh; the normals over flat arrays
// agree with OpenMesh's own.
#include "MeshFiles.h"
#include "PublicMeshes.h"
#include "TestShapes.h"
#include "mesh/FlatNormals.h"
#include "mesh/MeshBridge.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshWriter.h"
#include "scene/MeshBuild.h"
#include "scene/SceneColoring.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>

namespace {
namespace fs = std::filesystem;

// Every value of two arrays (or both absent).
void expectSameArray(vtkDataArray* a, vtkDataArray* b, const std::string& what) {
  ASSERT_EQ(a == nullptr, b == nullptr) << what;
  if (a == nullptr) {
    return;
  }
  ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples()) << what;
  ASSERT_EQ(a->GetNumberOfComponents(), b->GetNumberOfComponents()) << what;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i) {
    const double x = a->GetTuple(i / a->GetNumberOfComponents())[i % a->GetNumberOfComponents()];
    const double y = b->GetTuple(i / b->GetNumberOfComponents())[i % b->GetNumberOfComponents()];
    if (x != y) {
      FAIL() << what << ": value " << i << " is " << x << " drawn first, " << y
             << " after the build";
    }
  }
}

void expectSamePolyData(vtkPolyData* drawn, vtkPolyData* built, const std::string& file) {
  expectSameArray(drawn->GetPoints()->GetData(), built->GetPoints()->GetData(), file + " points");
  expectSameArray(drawn->GetPolys()->GetOffsetsArray(), built->GetPolys()->GetOffsetsArray(),
                  file + " face offsets");
  expectSameArray(drawn->GetPolys()->GetConnectivityArray(),
                  built->GetPolys()->GetConnectivityArray(), file + " face corners");
  expectSameArray(drawn->GetPointData()->GetNormals(), built->GetPointData()->GetNormals(),
                  file + " normals");
  expectSameArray(drawn->GetPointData()->GetScalars(), built->GetPointData()->GetScalars(),
                  file + " colours");
}

// Opens `file` the two-step way and checks the first frame's polydata
// against the built mesh's: the same when the direct build took it (true),
// else replaced by the mesh's (false).
bool expectDraftMatchesBuild(const std::string& file, bool mustMatch = true) {
  SCOPED_TRACE(file);
  qv::MeshDraft draft = qv::readMeshDraft(file);
  EXPECT_TRUE(draft.drawable());
  qv::Scene scene;
  const std::size_t i = qv::addDraft(scene, "m", file, std::move(draft));
  EXPECT_TRUE(qv::meshBuildPending(scene.at(i)));
  vtkSmartPointer<vtkPolyData> drawn = scene.at(i).polyData;
  const qv::BuildFinish f = qv::finishMeshBuild(scene, i);
  EXPECT_TRUE(f.finished);
  EXPECT_FALSE(qv::meshBuildPending(scene.at(i)));
  if (mustMatch) {
    EXPECT_FALSE(f.polyDataReplaced) << "the direct build refused it";
  }
  EXPECT_EQ(scene.at(i).polyData.Get() == drawn.Get(), !f.polyDataReplaced);
  expectSamePolyData(scene.at(i).polyData, qv::toPolyData(*scene.at(i).mesh), file);
  // And what loadMesh, the one-step way, makes of the file.
  const qv::LoadedMesh whole = qv::loadMesh(file);
  EXPECT_EQ(whole.warnings, scene.at(i).loadWarnings);
  EXPECT_EQ(whole.fields.size(), scene.at(i).fields.size());
  expectSamePolyData(scene.at(i).polyData, qv::toPolyData(*whole.mesh), file);
  return !f.polyDataReplaced;
}

} // namespace

TEST(FlatNormals, AgreeWithOpenMeshsOnTrianglesAndPolygons) {
  for (qv::PolyMesh mesh : {qvtest::makeTorus(40, 20, 1.0, 0.3), qvtest::makeCube()}) {
    qv::PolyMesh reference = mesh;
    reference.request_face_normals();
    reference.request_vertex_normals();
    reference.update_normals(); // OpenMesh's circulators
    qv::computeNormals(mesh);   // over flat arrays
    for (const auto vh : mesh.vertices()) {
      EXPECT_LT((mesh.normal(vh) - reference.normal(vh)).norm(), 1e-5f) << "vertex " << vh.idx();
    }
    for (const auto fh : mesh.faces()) {
      EXPECT_LT((mesh.normal(fh) - reference.normal(fh)).norm(), 1e-5f) << "face " << fh.idx();
    }
  }
}

TEST(FlatNormals, HalvesOnTwoThreadsGiveTheNormalsOfOneSum) {
  // Above the size where the faces are summed in two halves: every vertex
  // normal is still the normalized sum (within float rounding) and unit.
  qv::PolyMesh torus = qvtest::makeTorus(700, 300, 1.0, 0.3);
  torus.triangulate(); // 420k triangles
  std::vector<std::uint32_t> corners;
  for (const auto fh : torus.faces()) {
    for (const auto vh : torus.fv_range(fh)) {
      corners.push_back(static_cast<std::uint32_t>(vh.idx()));
    }
  }
  const qv::FlatNormals n =
      qv::computeFlatNormals(torus.points()[0].data(), torus.n_vertices(),
                             {corners.data(), nullptr, torus.n_faces()}, false);
  for (const auto vh : torus.vertices()) {
    const auto& p = torus.point(vh);
    // A torus's normal points from the tube's centre circle to the point.
    const float rho = std::hypot(p[0], p[1]);
    const qv::PolyMesh::Normal expected =
        qv::PolyMesh::Normal(p[0] - p[0] / rho, p[1] - p[1] / rho, p[2]).normalized();
    const float* v = n.vertex.data() + 3 * vh.idx();
    // (The generated torus faces inward: every normal is the opposite.)
    EXPECT_NEAR(v[0] * expected[0] + v[1] * expected[1] + v[2] * expected[2], -1.0, 1e-3)
        << "vertex " << vh.idx();
  }
  const qv::FlatNormals again =
      qv::computeFlatNormals(torus.points()[0].data(), torus.n_vertices(),
                             {corners.data(), nullptr, torus.n_faces()}, false);
  EXPECT_EQ(n.vertex, again.vertex) << "two runs differ";
}

TEST(MeshDraft, DrawsWhatTheBuiltMeshDrawsForGeneratedFiles) {
  qvtest::TempDir dir;
  qv::PolyMesh torus = qvtest::makeTorus(64, 32, 1.0, 0.35);
  torus.triangulate(); // quads stay quads in PLY, which OpenMesh's reader builds
  qv::computeNormals(torus);
  qv::SaveOptions plain;
  plain.normals = false;
  qv::saveMesh(torus, dir.file("torus.ply"), plain);
  qv::saveMesh(torus, dir.file("torus-normals.ply")); // with the mesh's normals
  qv::saveMesh(torus, dir.file("torus.stl"));
  qv::SaveOptions ascii;
  ascii.binary = false;
  qv::saveMesh(torus, dir.file("torus-ascii.ply"), ascii);
  torus.request_vertex_colors();
  for (const auto vh : torus.vertices()) {
    torus.set_color(vh, qv::PolyMesh::Color(vh.idx() % 256, 40, 200));
  }
  qv::saveMesh(torus, dir.file("torus-colours.ply"));
  for (const char* name :
       {"torus.ply", "torus-normals.ply", "torus.stl", "torus-ascii.ply", "torus-colours.ply"}) {
    expectDraftMatchesBuild(dir.file(name));
  }
}

TEST(MeshDraft, DrawsWhatTheBuiltMeshDrawsForEveryPublicMesh) {
  qvtest::TempDir dir;
  const std::vector<std::string> files = qvtest::publicMeshesAsPlyAndStl(dir);
  if (files.empty()) {
    GTEST_SKIP() << "no public meshes at " << qvtest::publicMeshDir().string();
  }
  int checked = 0;
  for (const std::string& file : files) {
    qv::MeshDraft d = qv::readMeshDraft(file);
    if (!d.drawable()) {
      continue; // polygons (PLY keeps them), or faces a reader drops
    }
    // Some public meshes have edges of three faces: those are drawn again.
    checked += expectDraftMatchesBuild(file, false) ? 1 : 0;
  }
  EXPECT_GE(checked, 8) << "fewer meshes than expected were drawn before their build";
}

TEST(MeshDraft, AMeshTheDirectBuildRefusesIsDrawnAgainFromItsMesh) {
  // Three triangles on one edge: drawable as flat arrays, but OpenMesh
  // re-adds one on copied vertices, so the first frame's polydata goes.
  qvtest::TempDir dir;
  std::vector<qvtest::Triangle> tris = {
      {0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 0, 0, 0, 0, -1, 0}, {0, 0, 0, 1, 0, 0, 0, 0, 1}};
  const std::string file = dir.write("fin.stl", qvtest::binaryStl(tris));
  qv::MeshDraft draft = qv::readMeshDraft(file);
  ASSERT_TRUE(draft.drawable());
  qv::Scene scene;
  const std::size_t i = qv::addDraft(scene, "fin", file, std::move(draft));
  vtkSmartPointer<vtkPolyData> drawn = scene.at(i).polyData;
  EXPECT_EQ(drawn->GetNumberOfPoints(), 5);
  const qv::BuildFinish f = qv::finishMeshBuild(scene, i);
  EXPECT_TRUE(f.polyDataReplaced);
  EXPECT_NE(scene.at(i).polyData.Get(), drawn.Get());
  EXPECT_EQ(scene.at(i).polyData->GetNumberOfPoints(),
            static_cast<vtkIdType>(scene.at(i).mesh->n_vertices()));
  EXPECT_GT(scene.at(i).mesh->n_vertices(), 5u) << "OpenMesh copied no vertex";
  ASSERT_FALSE(f.warnings.empty());
  EXPECT_NE(f.warnings.front().find("non-manifold"), std::string::npos) << f.warnings.front();
  const qv::LoadedMesh whole = qv::loadMesh(file);
  EXPECT_EQ(whole.warnings, scene.at(i).loadWarnings);
  expectSamePolyData(scene.at(i).polyData, qv::toPolyData(*whole.mesh), file);
}

TEST(MeshDraft, AFileThatFailsValidationHasNoDraft) {
  qvtest::TempDir dir;
  std::string ply = qvtest::binaryPlyTetrahedron(false);
  ply.resize(ply.size() - 5); // the last face cut short
  const std::string file = dir.write("cut.ply", ply);
  EXPECT_THROW(qv::readMeshDraft(file), qv::MeshLoadError);
  const std::string nan =
      dir.write("nan.stl", qvtest::binaryStl({{0, 0, 0, 1, 0, 0, 0, std::nanf(""), 0}}));
  try {
    qv::readMeshDraft(nan);
    FAIL() << "a NaN vertex was drawn";
  } catch (const qv::MeshLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nan.stl"), std::string::npos) << e.what();
  }
}

TEST(MeshDraft, ColouringAnObjectStillBeingBuiltWaitsForItsArrays) {
  qvtest::TempDir dir;
  const std::string path =
      dir.write("q.ply", "ply\nformat ascii 1.0\n"
                         "element vertex 4\nproperty float x\nproperty float y\n"
                         "property float z\nproperty float quality\n"
                         "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
                         "0 0 0 0.5\n1 0 0 1.5\n1 1 0 2.5\n0 1 0 -2\n"
                         "3 0 1 2\n3 0 2 3\n");
  qv::Scene scene;
  const std::size_t i = qv::addDraft(scene, "q", path, qv::readMeshDraft(path));
  ASSERT_TRUE(qv::meshBuildPending(scene.at(i)));
  EXPECT_TRUE(scene.at(i).fields.empty()) << "the arrays come with the mesh";
  qv::Coloring c;
  c.array = "quality";
  EXPECT_EQ(qv::setColoring(scene, i, c), "");
  EXPECT_FALSE(qv::meshBuildPending(scene.at(i)));
  ASSERT_NE(scene.at(i).colorField, nullptr);
  EXPECT_EQ(scene.at(i).colorField->values, (std::vector<double>{0.5, 1.5, 2.5, -2.0}));
  c.array = "mean-curvature"; // computed from the mesh, which is there now
  EXPECT_EQ(qv::setColoring(scene, i, c), "");
  EXPECT_EQ(scene.at(i).colorField->tuples(), 4u);
}
