// SPDX-License-Identifier: BSD-3-Clause
// The public meshes of /work/shared/meshes (when present): quatview's loader
// against VTK's readers on files nobody on this project wrote.
#include "VtkReference.h"
#include "meshio/MeshInfo.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"
#include "meshio/formats/PlyHeader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iostream>
#include <sstream>

namespace {
namespace fs = std::filesystem;

fs::path meshDir() {
  return fs::path(QUATVIEW_SHARED_DIR) / "meshes";
}

#define REQUIRE_SHARED_MESHES()                                                                    \
  if (!fs::is_directory(meshDir())) {                                                              \
    GTEST_SKIP() << "no public meshes at " << meshDir().string();                                  \
  }

std::vector<fs::path> filesWith(const std::string& ext) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(meshDir())) {
    if (entry.path().extension() == ext) {
      out.push_back(entry.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool usesTexcoordsOrNormals(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("vt ", 0) == 0 || line.rfind("vn ", 0) == 0) {
      return true;
    }
  }
  return false;
}
} // namespace

TEST(MeshPublic, ObjFilesAgreeWithVtkOnBoundsAreaAndFaces) {
  REQUIRE_SHARED_MESHES();
  const auto files = filesWith(".obj");
  ASSERT_FALSE(files.empty());
  for (const fs::path& p : files) {
    SCOPED_TRACE(p.string());
    qv::LoadedMesh ours;
    ASSERT_NO_THROW(ours = qv::loadMesh(p.string()));
    const qvtest::MeshSummary a = qvtest::summarize(ours);
    const qvtest::MeshSummary b = qvtest::readWithVtk(p.string());
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(a.bounds[i], b.bounds[i], 1e-5 * (1.0 + std::fabs(b.bounds[i]))) << i;
    }
    // OpenMesh re-adds non-manifold faces on copies: same faces, same area.
    EXPECT_NEAR(a.area, b.area, 1e-5 * b.area);
    EXPECT_EQ(a.polygons + ours.droppedFaces, b.polygons);
    if (!usesTexcoordsOrNormals(p)) {
      // vtkOBJReader splits vertices by vt/vn; without them the counts match
      // up to the copies OpenMesh made for non-manifold faces.
      EXPECT_EQ(a.points - ours.duplicatedVertices, b.points);
    }
    const qv::MeshInfo info = qv::computeMeshInfo(ours);
    EXPECT_EQ(info.eulerCharacteristic, static_cast<long long>(info.vertices) -
                                            static_cast<long long>(info.edges) +
                                            static_cast<long long>(info.faces));
  }
}

TEST(MeshPublic, KnownPropertiesOfTheCollection) {
  REQUIRE_SHARED_MESHES();
  auto load = [](const char* name) {
    return qv::loadMesh((meshDir() / name).string());
  };
  if (fs::exists(meshDir() / "suzanne.obj")) {
    const qv::LoadedMesh m = load("suzanne.obj");
    EXPECT_GT(qv::computeMeshInfo(m).faceSizes.count(4), 0u); // quads stay quads
    EXPECT_TRUE(m.normalsFromFile);
  }
  if (fs::exists(meshDir() / "beetle.obj")) {
    const qv::MeshInfo info = qv::computeMeshInfo(load("beetle.obj"));
    EXPECT_GT(info.nonManifoldEdges + info.nonManifoldVertices, 0u);
    EXPECT_FALSE(info.closed);
  }
  if (fs::exists(meshDir() / "stanford-bunny.obj")) {
    const qv::MeshInfo info = qv::computeMeshInfo(load("stanford-bunny.obj"));
    EXPECT_GT(info.boundaryLoops, 0u); // a scan with holes
    EXPECT_FALSE(info.volume.has_value());
  }
}

TEST(MeshPublic, IgeaTriangleStripsLoadAsTrianglesOnVtksVertices) {
  REQUIRE_SHARED_MESHES();
  const fs::path igea = meshDir() / "igea.ply";
  if (!fs::exists(igea)) {
    GTEST_SKIP() << "no igea.ply in " << meshDir().string();
  }
  // Issue 15: its one 'tristrips' record (-1 restarts) becomes triangles.
  qv::LoadedMesh ours;
  ASSERT_NO_THROW(ours = qv::loadMesh(igea.string()));
  const qv::MeshInfo info = qv::computeMeshInfo(ours);
  EXPECT_GT(info.faces, 100000u);
  EXPECT_EQ(info.faceSizes.size(), 1u); // triangles only
  EXPECT_EQ(info.nonManifoldEdges, 0u);
  EXPECT_TRUE(info.closed); // the head is one closed surface
  EXPECT_EQ(info.eulerCharacteristic, 2);
  EXPECT_FALSE(info.facesInward);
  const qvtest::MeshSummary a = qvtest::summarize(ours);
  const qvtest::MeshSummary vtk = qvtest::readWithVtk(igea.string());
  EXPECT_EQ(a.points, vtk.points);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(a.bounds[i], vtk.bounds[i], 1e-5 * (1.0 + std::fabs(vtk.bounds[i]))) << i;
  }
  if (vtk.polygons > 0) { // vtkPLYReader reads strips too: the same surface
    EXPECT_NEAR(a.area, vtk.area, 1e-5 * vtk.area);
  }
  std::cout << "[public] igea.ply: " << info.faces << " triangles from strips, VTK " << vtk.polygons
            << " cells" << std::endl;
}
