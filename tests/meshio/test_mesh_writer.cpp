// SPDX-License-Identifier: BSD-3-Clause
// saveMesh in every format, and its atomicity: the old file survives any
// failure, and no temporary file is left behind.
#include "MeshFiles.h"
#include "TestShapes.h"
#include "meshio/MeshInfo.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshSaveError.h"
#include "meshio/MeshWriter.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <sstream>

namespace {
namespace fs = std::filesystem;

std::string contentOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t filesIn(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

// Same points, in the same order except for STL, whose reader merges corners
// in the order triangles list them. OBJ keeps 9 decimals (OpenMesh's writer
// uses fixed-point), so tiny coordinates round to 0 there.
void expectSameGeometry(const qv::PolyMesh& a, const qv::PolyMesh& b, const std::string& ext) {
  ASSERT_EQ(a.n_vertices(), b.n_vertices());
  if (ext == "stl") {
    auto sorted = [](const qv::PolyMesh& m) {
      std::vector<std::array<float, 3>> p;
      for (const auto vh : m.vertices()) {
        p.push_back({m.point(vh)[0], m.point(vh)[1], m.point(vh)[2]});
      }
      std::sort(p.begin(), p.end());
      return p;
    };
    EXPECT_EQ(sorted(a), sorted(b));
    return;
  }
  const float tolerance = ext == "obj" ? 1e-8f : 0.0f;
  for (const auto vh : a.vertices()) {
    EXPECT_LE((a.point(vh) - b.point(vh)).norm(), tolerance) << vh.idx();
  }
}
} // namespace

TEST(MeshWriter, EveryFormatRoundTrips) {
  qvtest::TempDir dir;
  const qv::PolyMesh torus = qvtest::makeTorus(10, 6, 2.0, 0.7);
  for (const char* ext : {"obj", "off", "ply", "om", "stl"}) {
    SCOPED_TRACE(ext);
    const std::string path = dir.file(std::string("torus.") + ext);
    qv::saveMesh(torus, path);
    const qv::LoadedMesh back = qv::loadMesh(path);
    expectSameGeometry(torus, *back.mesh, ext);
    const qv::MeshInfo info = qv::computeMeshInfo(back);
    EXPECT_TRUE(info.closed);
    EXPECT_EQ(info.eulerCharacteristic, 0);
    // STL holds triangles: the quads come back split in two.
    EXPECT_EQ(back.mesh->n_faces(),
              std::string(ext) == "stl" ? 2 * torus.n_faces() : torus.n_faces());
    if (std::string(ext) != "stl") {
      EXPECT_TRUE(back.normalsFromFile);
    }
  }
  EXPECT_EQ(filesIn(dir.path()), 5u); // no temporary files left
}

TEST(MeshWriter, BinaryAndAsciiPlyAndColours) {
  qvtest::TempDir dir;
  qv::PolyMesh cube = qvtest::makeCube();
  cube.request_vertex_colors();
  for (const auto vh : cube.vertices()) {
    cube.set_color(vh, qv::PolyMesh::Color(static_cast<unsigned char>(30 * vh.idx()), 7, 200));
  }
  const std::string bin = dir.file("bin.ply");
  const std::string txt = dir.file("txt.ply");
  qv::saveMesh(cube, bin);
  qv::SaveOptions ascii;
  ascii.binary = false;
  qv::saveMesh(cube, txt, ascii);
  EXPECT_NE(contentOf(bin).find("format binary_little_endian"), std::string::npos);
  EXPECT_NE(contentOf(txt).find("format ascii"), std::string::npos);
  for (const std::string& path : {bin, txt}) {
    const qv::LoadedMesh back = qv::loadMesh(path);
    ASSERT_TRUE(back.colorsFromFile);
    EXPECT_EQ(back.mesh->color(qv::PolyMesh::VertexHandle(5)), qv::PolyMesh::Color(150, 7, 200));
    EXPECT_EQ(qv::computeMeshInfo(back).faceSizes.at(4), 6u);
  }
}

TEST(MeshWriter, ReplacesAnExistingFileAtomically) {
  qvtest::TempDir dir;
  const std::string path = dir.write("mesh.off", "old content\n");
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  qv::saveMesh(qvtest::makeCube(), path);
  EXPECT_EQ(qv::loadMesh(path).mesh->n_faces(), 6u);
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(filesIn(dir.path()), 1u);
}

TEST(MeshWriter, FailureLeavesTheOldFileAndNoTemporaryFile) {
  qvtest::TempDir dir;
  const std::string path = dir.write("keep.ply", "precious\n");
  qv::PolyMesh broken = qvtest::makeCube();
  broken.set_point(qv::PolyMesh::VertexHandle(3),
                   qv::PolyMesh::Point(std::numeric_limits<float>::quiet_NaN(), 0, 0));
  try {
    qv::saveMesh(broken, path);
    ADD_FAILURE() << "saved a mesh with NaN";
  } catch (const qv::MeshSaveError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(std::string(e.what()),
              path + ": vertex 3 has a non-finite coordinate; nothing was written");
  }
  EXPECT_EQ(contentOf(path), "precious\n");
  EXPECT_EQ(filesIn(dir.path()), 1u);
}

TEST(MeshWriter, RenameFailureRemovesTheTemporaryFile) {
  qvtest::TempDir dir;
  // A non-empty directory where the file should go: writing succeeds, the
  // rename cannot, and the directory must stay as it was.
  fs::create_directories(dir.path() / "target.obj" / "inside");
  try {
    qv::saveMesh(qvtest::makeCube(), dir.file("target.obj"));
    ADD_FAILURE() << "replaced a directory";
  } catch (const qv::MeshSaveError& e) {
    EXPECT_NE(e.problem().find("is a directory"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(dir.path() / "target.obj" / "inside"));
  EXPECT_EQ(filesIn(dir.path()), 1u);
}

TEST(MeshWriter, ClearErrorsForBadTargets) {
  qvtest::TempDir dir;
  const qv::PolyMesh cube = qvtest::makeCube();
  auto problemOf = [&](const std::string& path) {
    try {
      qv::saveMesh(cube, path);
    } catch (const qv::MeshSaveError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u);
      return e.problem();
    }
    return std::string("(saved)");
  };
  EXPECT_EQ(problemOf(dir.file("mesh.xyz")), "has an unknown extension '.xyz'; quatview writes "
                                             ".obj, .off, .ply, .stl, .om, .vtp and .vtu files");
  EXPECT_NE(problemOf(dir.file("no/such/dir/mesh.ply")).find("does not exist"), std::string::npos);
  EXPECT_EQ(filesIn(dir.path()), 0u);
}

TEST(MeshWriter, StlTriangulatesACopyOnly) {
  qvtest::TempDir dir;
  const qv::PolyMesh cube = qvtest::makeCube();
  qv::saveMesh(cube, dir.file("cube.stl"));
  EXPECT_EQ(cube.n_faces(), 6u);
  EXPECT_EQ(contentOf(dir.file("cube.stl")).size(), 84u + 50u * 12u); // binary by default
  const qv::MeshInfo info = qv::computeMeshInfo(qv::loadMesh(dir.file("cube.stl")));
  EXPECT_EQ(info.faces, 12u);
  EXPECT_NEAR(*info.volume, 1.0, 1e-9);
}
