// SPDX-License-Identifier: BSD-3-Clause
// Statistics with known answers, their JSON form, and the info command.
#include "MeshFiles.h"
#include "TestShapes.h"
#include "mesh/MeshBridge.h"
#include "mesh/Primitives.h"
#include "meshio/MeshInfo.h"
#include "meshio/MeshInfoJson.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshWriter.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {
qv::LoadedMesh loadText(const qvtest::TempDir& dir, const std::string& name, const char* text) {
  return qv::loadMesh(dir.write(name, text));
}
} // namespace

TEST(MeshInfo, CubeFromPrimitives) {
  const qv::MeshInfo info = qv::computeMeshInfo(qvtest::makeCube());
  EXPECT_EQ(info.vertices, 8u);
  EXPECT_EQ(info.faces, 6u);
  EXPECT_EQ(info.edges, 12u);
  EXPECT_EQ(info.faceSizes, (std::map<std::size_t, std::size_t>{{4, 6}}));
  EXPECT_NEAR(info.area, 6.0, 1e-12);
  ASSERT_TRUE(info.volume.has_value());
  EXPECT_NEAR(*info.volume, 1.0, 1e-12);
  EXPECT_TRUE(info.closed);
  EXPECT_EQ(info.eulerCharacteristic, 2);
  EXPECT_EQ(info.boundaryEdges, 0u);
  EXPECT_EQ(info.boundaryLoops, 0u);
  ASSERT_TRUE(info.bounds.has_value());
  EXPECT_EQ(*info.bounds, (std::array<double, 6>{0, 1, 0, 1, 0, 1}));
  EXPECT_EQ(*info.center, (std::array<double, 3>{0.5, 0.5, 0.5}));
}

TEST(MeshInfo, OpenCylinderHasTwoBoundaryLoopsAndNoVolume) {
  const qv::MeshInfo info = qv::computeMeshInfo(qvtest::makeOpenCylinder(16, 3, 1.0, 2.0));
  EXPECT_EQ(info.boundaryLoops, 2u);
  EXPECT_EQ(info.boundaryEdges, 32u);
  EXPECT_EQ(info.eulerCharacteristic, 0);
  EXPECT_FALSE(info.closed);
  EXPECT_FALSE(info.volume.has_value());
}

TEST(MeshInfo, TorusIsClosedWithEulerCharacteristicZero) {
  const double R = 2.0, r = 0.5;
  const qv::MeshInfo info = qv::computeMeshInfo(qvtest::makeTorus(64, 32, R, r));
  EXPECT_TRUE(info.closed);
  EXPECT_EQ(info.eulerCharacteristic, 0);
  EXPECT_EQ(info.nonManifoldVertices, 0u);
  const double pi = 3.14159265358979323846;
  ASSERT_TRUE(info.volume.has_value());
  EXPECT_NEAR(*info.volume, 2 * pi * pi * R * r * r, 0.01 * 2 * pi * pi * R * r * r);
  EXPECT_NEAR(info.area, 4 * pi * pi * R * r, 0.01 * 4 * pi * pi * R * r);
}

TEST(MeshInfo, CubeFileHasTheSameAnswers) {
  qvtest::TempDir dir;
  const qv::MeshInfo info = qv::computeMeshInfo(loadText(dir, "cube.obj", qvtest::kCubeObj));
  EXPECT_EQ(info.edges, 12u);
  EXPECT_EQ(info.eulerCharacteristic, 2);
  EXPECT_TRUE(info.closed);
  EXPECT_EQ(info.format, "obj");
}

TEST(MeshInfo, BowtieHasOneNonManifoldVertex) {
  qvtest::TempDir dir;
  const qv::MeshInfo info = qv::computeMeshInfo(loadText(dir, "bowtie.off", qvtest::kBowtieOff));
  EXPECT_EQ(info.nonManifoldVertices, 1u);
  EXPECT_EQ(info.nonManifoldEdges, 0u);
  EXPECT_EQ(info.boundaryEdges, 6u);
  EXPECT_FALSE(info.closed);
}

TEST(MeshInfo, ThreeTrianglesOnOneEdge) {
  qvtest::TempDir dir;
  const qv::MeshInfo info = qv::computeMeshInfo(loadText(dir, "fin.off", qvtest::kFinOff));
  EXPECT_EQ(info.nonManifoldEdges, 1u);
  EXPECT_EQ(info.nonManifoldFaces, 1u);
  EXPECT_EQ(info.duplicatedVertices, 3u);
  EXPECT_FALSE(info.closed);
  ASSERT_FALSE(info.warnings.empty());
}

TEST(MeshInfo, JsonHasEveryKey) {
  qvtest::TempDir dir;
  const auto j =
      qv::meshInfoToJson(qv::computeMeshInfo(loadText(dir, "cube.off", qvtest::kCubeOff)));
  for (const char* key : {"file",
                          "format",
                          "vertices",
                          "faces",
                          "edges",
                          "face_sizes",
                          "bounds",
                          "center",
                          "area",
                          "volume",
                          "closed",
                          "boundary_edges",
                          "boundary_loops",
                          "non_manifold_edges",
                          "non_manifold_vertices",
                          "isolated_vertices",
                          "dropped_faces",
                          "euler_characteristic",
                          "normals_from_file",
                          "colors_from_file",
                          "warnings"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["face_sizes"].dump(), R"({"4":6})");
  EXPECT_EQ(j["bounds"].size(), 6u);
  EXPECT_NEAR(j["volume"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(j["euler_characteristic"].get<int>(), 2);
  EXPECT_TRUE(j["warnings"].is_array());
}

TEST(MeshInfo, JsonVolumeIsNullForAnOpenMesh) {
  const auto j = qv::meshInfoToJson(qv::computeMeshInfo(qvtest::makeOpenCylinder(8, 1, 1.0, 1.0)));
  EXPECT_TRUE(j["volume"].is_null());
  EXPECT_EQ(j["boundary_loops"].get<int>(), 2);
}

// Orientation (issue 15): a closed mesh whose faces point inward says so,
// with its signed volume; one that points outward does not.
TEST(MeshInfo, InwardFacesGiveANegativeSignedVolumeAndAWarning) {
  qvtest::TempDir dir;
  // The cube of kCubeOff with every face's corners in the other order.
  const char* inward = "OFF\n8 6 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
                       "4 1 3 2 0\n4 6 7 5 4\n4 4 5 1 0\n4 3 7 6 2\n4 2 6 4 0\n4 5 7 3 1\n";
  const auto in = qv::meshInfoToJson(qv::computeMeshInfo(loadText(dir, "in.off", inward)));
  EXPECT_NEAR(in["signed_volume"].get<double>(), -1.0, 1e-12);
  EXPECT_NEAR(in["volume"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(in["faces_inward"], true);
  ASSERT_EQ(in["warnings"].size(), 1u);
  EXPECT_NE(in["warnings"][0].get<std::string>().find("the faces point inward"), std::string::npos);
  const auto out =
      qv::meshInfoToJson(qv::computeMeshInfo(loadText(dir, "out.off", qvtest::kCubeOff)));
  EXPECT_NEAR(out["signed_volume"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(out["faces_inward"], false);
  EXPECT_TRUE(out["warnings"].empty());
  // The sample the window opens with faces outwards (a section shows its inside).
  const qv::MeshInfo trefoil = qv::computeMeshInfo(qv::makeTrefoilKnot());
  ASSERT_TRUE(trefoil.signedVolume.has_value());
  EXPECT_GT(*trefoil.signedVolume, 0.0);
  // An open mesh has no signed volume either.
  EXPECT_TRUE(qv::meshInfoToJson(
                  qv::computeMeshInfo(qvtest::makeOpenCylinder(8, 1, 1.0, 1.0)))["signed_volume"]
                  .is_null());
}

// What each stage holds (--info's "memory"): the parsed arrays are the
// draft's own, the drawn surface's count is the polydata VTK makes of the
// mesh, the halfedge mesh OpenMesh's arrays: 16 bytes a halfedge, a
// vertex's halfedge, point and normal, a face's halfedge, and its flags.
TEST(MeshInfo, MemoryPerStageIsWhatEachStageHolds) {
  qvtest::TempDir dir;
  const std::string path = dir.file("knot.ply");
  qv::saveMesh(qv::makeTrefoilKnot(300, 20), path); // 6,000 quads
  const qv::MeshDraft draft = qv::readMeshDraft(path);
  const qv::MeshArrays& a = draft.scan.arrays;
  const qv::LoadedMesh loaded = qv::loadMesh(path);
  const qv::MeshInfo info = qv::computeMeshInfo(loaded);
  EXPECT_EQ(info.memory.parsedArrays,
            4 * (a.points.size() + a.normals.size() + a.faceIndices.size()) + a.colors.size() +
                sizeof(std::size_t) * a.faceOffsets.size());
  const auto vtkBytes =
      static_cast<double>(qv::toPolyData(*loaded.mesh)->GetActualMemorySize()) * 1024;
  EXPECT_NEAR(static_cast<double>(info.memory.drawnSurface), vtkBytes, 0.03 * vtkBytes);
  const double perFace = double(info.memory.halfedgeMesh) / double(info.faces);
  // At least the connectivity, points and vertex normals; at most that and
  // 16 bytes more for each vertex and face (other normals, status bits).
  const double nv = double(info.vertices), nf = double(info.faces);
  const double least = (32.0 * double(loaded.mesh->n_edges()) + 28.0 * nv + 4.0 * nf) / nf;
  EXPECT_GE(perFace, least);
  EXPECT_LE(perFace, least + 16.0 * (nv + nf) / nf);
  const nlohmann::ordered_json j = qv::meshInfoToJson(info);
  EXPECT_EQ(j["memory"]["halfedge_mesh_bytes"], info.memory.halfedgeMesh);
  EXPECT_NEAR(j["memory"]["bytes_per_face"]["halfedge_mesh"].get<double>(), perFace, 0.05);
}
