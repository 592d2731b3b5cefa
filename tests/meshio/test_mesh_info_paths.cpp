// SPDX-License-Identifier: BSD-3-Clause
// What --info reports of a file read the fast way (the common PLY layout or
// the chunked STL merge, then the direct halfedge build) equals what it
// reports of the mesh OpenMesh's own reader makes of the same file, on
// generated meshes and on every public mesh saved as PLY and STL.
#include "MeshFiles.h"
#include "PublicMeshes.h"
#include "TestShapes.h"
#include "mesh/OpenMeshQuiet.h"
#include "meshio/MeshInfo.h"
#include "meshio/MeshInfoJson.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshWriter.h"

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <filesystem>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {
namespace fs = std::filesystem;

// The statistics of the mesh loadMesh builds and of OpenMesh's reading of
// the file (which OpenMesh's reader would also have been for the old path).
void expectSameInfo(const std::string& file) {
  SCOPED_TRACE(file);
  const qv::LoadedMesh fast = qv::loadMesh(file);
  qv::PolyMesh old;
  {
    qv::OpenMeshQuiet quiet;
    ASSERT_TRUE(OpenMesh::IO::read_mesh(old, file));
  }
  // "memory" is the mesh's in memory (OpenMesh's reader requests no normals
  // here), not the file's: the rest must agree.
  auto ours = qv::meshInfoToJson(qv::computeMeshInfo(*fast.mesh));
  auto theirs = qv::meshInfoToJson(qv::computeMeshInfo(old));
  ours.erase("memory");
  theirs.erase("memory");
  EXPECT_EQ(ours.dump(1), theirs.dump(1));
}

TEST(MeshInfoPaths, TheFastPathsInfoIsOpenMeshsOnGeneratedMeshes) {
  qvtest::TempDir dir;
  qv::PolyMesh torus = qvtest::makeTorus(90, 40, 1.0, 0.35);
  torus.triangulate();
  qv::computeNormals(torus);
  qv::saveMesh(torus, dir.file("torus.ply"));
  qv::saveMesh(torus, dir.file("torus.stl"));
  qv::PolyMesh cylinder = qvtest::makeOpenCylinder(48, 30, 0.5, 2.0); // boundaries
  cylinder.triangulate();
  qv::saveMesh(cylinder, dir.file("cylinder.ply"));
  qv::saveMesh(cylinder, dir.file("cylinder.stl"));
  for (const char* name : {"torus.ply", "torus.stl", "cylinder.ply", "cylinder.stl"}) {
    expectSameInfo(dir.file(name));
  }
}

TEST(MeshInfoPaths, TheFastPathsInfoIsOpenMeshsOnEveryPublicMesh) {
  qvtest::TempDir dir;
  const std::vector<std::string> files = qvtest::publicMeshesAsPlyAndStl(dir);
  if (files.empty()) {
    GTEST_SKIP() << "no public meshes at " << qvtest::publicMeshDir().string();
  }
  for (const std::string& file : files) {
    expectSameInfo(file);
  }
  EXPECT_GE(files.size(), 8u);
}

} // namespace
