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

TEST(MeshPublic, IgeaTriangleStripsGiveAClearErrorAndVtkAgreesOnVertices) {
  REQUIRE_SHARED_MESHES();
  const fs::path igea = meshDir() / "igea.ply";
  if (!fs::exists(igea)) {
    GTEST_SKIP() << "no igea.ply in " << meshDir().string();
  }
  try {
    qv::loadMesh(igea.string());
    ADD_FAILURE() << "igea.ply loaded although quatview does not read triangle strips";
  } catch (const qv::MeshLoadError& e) {
    EXPECT_NE(e.problem().find("triangle strips, which are not supported"), std::string::npos)
        << e.what();
  }
  // What is comparable: the vertices the header declares, and their bounds.
  std::ifstream in(igea, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  const qv::PlyHeader header = qv::parsePlyHeader(bytes.str());
  const qvtest::MeshSummary vtk = qvtest::readWithVtk(igea.string());
  ASSERT_NE(header.find("vertex"), nullptr);
  EXPECT_EQ(header.find("vertex")->count, vtk.points);
  EXPECT_GT(vtk.bounds[1], vtk.bounds[0]);
}
