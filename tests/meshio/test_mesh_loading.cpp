// SPDX-License-Identifier: BSD-3-Clause
// Each format loads from small hand-written files; counts, bounds and area
// agree with VTK's own readers on the same bytes.
#include "MeshFiles.h"
#include "TestShapes.h"
#include "VtkReference.h"
#include "mesh/OpenMeshQuiet.h"
#include "meshio/MeshInfo.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshWriter.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <glm/glm.hpp>

#include <atomic>
#include <cmath>
#include <gtest/gtest.h>
#include <thread>

namespace {
using qvtest::TempDir;

void expectSameAsVtk(const std::string& path, bool compareVertexCounts = true) {
  SCOPED_TRACE(path);
  const qv::LoadedMesh ours = qv::loadMesh(path);
  const qvtest::MeshSummary a = qvtest::summarize(ours);
  const qvtest::MeshSummary b = qvtest::readWithVtk(path);
  if (compareVertexCounts) {
    EXPECT_EQ(a.points, b.points);
  }
  EXPECT_EQ(a.polygons + ours.droppedFaces, b.polygons);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(a.bounds[i], b.bounds[i], 1e-6 * (1.0 + std::fabs(b.bounds[i]))) << i;
  }
  EXPECT_NEAR(a.area, b.area, 1e-6 * (1.0 + b.area));
}

bool hasWarning(const qv::LoadedMesh& m, const std::string& phrase) {
  for (const std::string& w : m.warnings) {
    if (w.find(phrase) != std::string::npos) {
      return true;
    }
  }
  return false;
}

void expectUnitCube(const qv::LoadedMesh& m) {
  const qv::MeshInfo info = qv::computeMeshInfo(m);
  EXPECT_EQ(info.vertices, 8u);
  EXPECT_EQ(info.faces, 6u);
  EXPECT_EQ(info.faceSizes.at(4), 6u);
  EXPECT_NEAR(info.area, 6.0, 1e-9);
  ASSERT_TRUE(info.volume.has_value());
  EXPECT_NEAR(*info.volume, 1.0, 1e-9);
  EXPECT_TRUE(info.closed);
}
} // namespace

TEST(MeshLoading, ObjCubeKeepsQuadsAndMatchesVtk) {
  TempDir dir;
  const std::string path = dir.write("cube.obj", qvtest::kCubeObj);
  const qv::LoadedMesh m = qv::loadMesh(path);
  expectUnitCube(m);
  EXPECT_EQ(m.format, "obj");
  EXPECT_FALSE(m.normalsFromFile);
  EXPECT_FALSE(m.colorsFromFile);
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
  EXPECT_TRUE(m.mesh->has_vertex_normals());
  EXPECT_NEAR(m.mesh->normal(qv::PolyMesh::VertexHandle(7)).norm(), 1.0f, 1e-6f);
  expectSameAsVtk(path);
}

TEST(MeshLoading, ObjNormalsAndTexcoordsFromFile) {
  TempDir dir;
  const std::string path = dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                                "vt 0 0\nvt 1 0\nvt 0 1\n"
                                                "vn 0 0 2\n"
                                                "f 1/1/1 2/2/1 3/3/1\n");
  const qv::LoadedMesh m = qv::loadMesh(path);
  EXPECT_TRUE(m.normalsFromFile);
  for (const auto vh : m.mesh->vertices()) {
    EXPECT_NEAR(m.mesh->normal(vh)[2], 1.0f, 1e-6f); // normalised
  }
  // vtkOBJReader splits vertices by texture coordinates and normals.
  expectSameAsVtk(path, false);
}

TEST(MeshLoading, ObjPartialNormalsAreRecomputedWithAWarning) {
  TempDir dir;
  const std::string path = dir.write("partial.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\n"
                                                    "f 1//1 2//1 3//1\nf 2 4 3\n");
  const qv::LoadedMesh m = qv::loadMesh(path);
  EXPECT_FALSE(m.normalsFromFile);
  EXPECT_TRUE(hasWarning(m, "no usable normal"));
  EXPECT_NEAR(m.mesh->normal(qv::PolyMesh::VertexHandle(3))[2], 1.0f, 1e-6f);
}

TEST(MeshLoading, ObjVertexColoursCrlfAndBom) {
  TempDir dir;
  const std::string path = dir.write("col.obj", "\xEF\xBB\xBFv 0 0 0 1 0 0\r\nv 1 0 0 0 1 0\r\n"
                                                "v 0 1 0 0 0 1\r\nf 1 2 3 # a comment\r\n");
  const qv::LoadedMesh m = qv::loadMesh(path);
  EXPECT_TRUE(m.colorsFromFile);
  EXPECT_EQ(m.mesh->n_faces(), 1u);
  const auto c = m.mesh->color(qv::PolyMesh::VertexHandle(1));
  EXPECT_EQ(int(c[0]), 0);
  EXPECT_EQ(int(c[1]), 255);
}

TEST(MeshLoading, OffCommentAfterHeaderStillGivesAllFaces) {
  TempDir dir;
  const qv::LoadedMesh m = qv::loadMesh(dir.write("cube.off", qvtest::kCubeOff));
  expectUnitCube(m);
  EXPECT_EQ(m.format, "off");
}

TEST(MeshLoading, OffCountsOnTheHeaderLine) {
  TempDir dir;
  const qv::LoadedMesh m =
      qv::loadMesh(dir.write("one.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0 0\n"));
  EXPECT_EQ(m.mesh->n_vertices(), 3u);
  EXPECT_EQ(m.mesh->n_faces(), 1u);
}

TEST(MeshLoading, CoffColoursAndNoffNormals) {
  TempDir dir;
  const qv::LoadedMesh c = qv::loadMesh(dir.write(
      "c.off", "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0.0 0.0 1.0 1.0\n"
               "3 0 1 2\n"));
  ASSERT_TRUE(c.colorsFromFile);
  EXPECT_EQ(int(c.mesh->color(qv::PolyMesh::VertexHandle(0))[0]), 255);
  EXPECT_EQ(int(c.mesh->color(qv::PolyMesh::VertexHandle(2))[2]), 255); // 1.0 as a float colour
  const qv::LoadedMesh n = qv::loadMesh(
      dir.write("n.off", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n"));
  EXPECT_TRUE(n.normalsFromFile);
  EXPECT_FALSE(n.colorsFromFile);
}

TEST(MeshLoading, AsciiPlyCubeMatchesVtk) {
  TempDir dir;
  const std::string path = dir.write("cube.ply", qvtest::kCubePly);
  expectUnitCube(qv::loadMesh(path));
  expectSameAsVtk(path);
}

TEST(MeshLoading, BinaryPlyBothByteOrdersMatchVtk) {
  TempDir dir;
  for (bool big : {false, true}) {
    const std::string path =
        dir.write(big ? "be.ply" : "le.ply", qvtest::binaryPlyTetrahedron(big));
    const qv::LoadedMesh m = qv::loadMesh(path);
    EXPECT_EQ(m.formatDetail, big ? "binary big-endian PLY" : "binary little-endian PLY");
    EXPECT_EQ(m.mesh->n_vertices(), 4u);
    EXPECT_EQ(m.mesh->n_faces(), 4u);
    ASSERT_TRUE(m.colorsFromFile);
    EXPECT_EQ(int(m.mesh->color(qv::PolyMesh::VertexHandle(2))[0]), 120);
    const qv::MeshInfo info = qv::computeMeshInfo(m);
    EXPECT_TRUE(info.closed);
    EXPECT_NEAR(*info.volume, 1.0 / 6.0, 1e-7);
    expectSameAsVtk(path);
  }
}

TEST(MeshLoading, PlyWithListsOpenMeshWouldMisread) {
  // A list on the vertices, an extra element with lists before the faces, a
  // texture-coordinate list on the faces and the data after a comment line.
  TempDir dir;
  qvtest::Bytes b;
  b.text("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
         "property float y\nproperty float z\nproperty list uchar float weights\n"
         "element material 1\nproperty list uchar uchar name\n"
         "element face 1\nproperty list uchar uint vertex_indices\n"
         "property list uchar float texcoord\ncomment the end\nend_header\n");
  for (int i = 0; i < 3; ++i) {
    b.f32(i == 1 ? 1.f : 0.f).f32(i == 2 ? 1.f : 0.f).f32(0).u8(2).f32(0.5f).f32(0.25f);
  }
  b.u8(3).u8('a').u8('b').u8('c');
  b.u8(3).u32(0).u32(1).u32(2).u8(6).f32(0).f32(0).f32(1).f32(0).f32(0).f32(1);
  const qv::LoadedMesh m = qv::loadMesh(dir.write("lists.ply", b.str()));
  EXPECT_EQ(m.mesh->n_vertices(), 3u);
  ASSERT_EQ(m.mesh->n_faces(), 1u);
  EXPECT_EQ(m.mesh->point(qv::PolyMesh::VertexHandle(2))[1], 1.0f);
}

TEST(MeshLoading, PointCloudLoadsAsOneWithoutAWarning) {
  TempDir dir;
  const qv::LoadedMesh m = qv::loadMesh(
      dir.write("cloud.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\n"
                             "property double y\nproperty double z\nend_header\n0 0 0\n1 2 3\n"));
  EXPECT_EQ(m.mesh->n_vertices(), 2u);
  EXPECT_TRUE(m.warnings.empty()) << "a point cloud is drawn as points: nothing is wrong with it";
  EXPECT_EQ(qv::computeMeshInfo(m).kind(), "point cloud");
}

TEST(MeshLoading, AsciiAndBinaryStlMatchVtk) {
  TempDir dir;
  const auto cube = qvtest::cubeTriangles();
  const std::string ascii = dir.write("cube-ascii.stl", qvtest::asciiStl(cube));
  // A binary header may begin with "solid": the exact size decides.
  const std::string binary = dir.write("cube-binary.stl", qvtest::binaryStl(cube, "solid cube"));
  for (const std::string& path : {ascii, binary}) {
    const qv::LoadedMesh m = qv::loadMesh(path);
    EXPECT_EQ(m.mesh->n_vertices(), 8u); // merged, as OpenMesh and VTK do
    EXPECT_EQ(m.mesh->n_faces(), 12u);
    EXPECT_FALSE(m.normalsFromFile);
    EXPECT_NEAR(m.mesh->normal(m.mesh->face_handle(0)).norm(), 1.0f, 1e-6f);
    const qv::MeshInfo info = qv::computeMeshInfo(m);
    EXPECT_TRUE(info.closed);
    EXPECT_NEAR(*info.volume, 1.0, 1e-9);
    expectSameAsVtk(path);
  }
  EXPECT_EQ(qv::loadMesh(ascii).formatDetail, "ASCII STL");
  EXPECT_EQ(qv::loadMesh(binary).formatDetail, "binary STL");
}

TEST(MeshLoading, OmWrittenByOpenMeshRoundTrips) {
  TempDir dir;
  const qv::PolyMesh torus = qvtest::makeTorus(12, 8, 2.0, 0.5);
  const std::string path = dir.file("torus.om");
  {
    qv::OpenMeshQuiet quiet;
    ASSERT_TRUE(OpenMesh::IO::write_mesh(torus, path, OpenMesh::IO::Options::VertexNormal));
  }
  const qv::LoadedMesh m = qv::loadMesh(path);
  EXPECT_EQ(m.mesh->n_vertices(), torus.n_vertices());
  EXPECT_EQ(m.mesh->n_faces(), torus.n_faces());
  EXPECT_TRUE(m.normalsFromFile);
  for (const auto vh : torus.vertices()) {
    EXPECT_EQ(m.mesh->point(vh), torus.point(vh));
  }
  EXPECT_EQ(qv::computeMeshInfo(m).eulerCharacteristic, 0);
}

TEST(MeshLoading, HandBuiltOmQuad) {
  TempDir dir;
  const qv::LoadedMesh m = qv::loadMesh(dir.write("quad.om", qvtest::omFile(qvtest::omQuad())));
  EXPECT_EQ(m.mesh->n_vertices(), 4u);
  ASSERT_EQ(m.mesh->n_faces(), 1u);
  EXPECT_EQ(m.mesh->valence(m.mesh->face_handle(0)), 4u);
  EXPECT_NEAR(qv::computeMeshInfo(m).area, 1.0, 1e-9);
}

TEST(MeshLoading, NonManifoldFacesBecomeWarnings) {
  TempDir dir;
  const qv::LoadedMesh m = qv::loadMesh(dir.write("fin.off", qvtest::kFinOff));
  EXPECT_EQ(m.fileNonManifoldEdges, 1u);
  EXPECT_EQ(m.nonManifoldFaces, 1u);
  EXPECT_EQ(m.duplicatedVertices, 3u);
  EXPECT_TRUE(hasWarning(m, "1 face was non-manifold and"));
  EXPECT_TRUE(hasWarning(m, "1 edge is shared by more than two faces"));
}

TEST(MeshLoading, DegenerateFacesAreDroppedWithAWarning) {
  TempDir dir;
  const qv::LoadedMesh m =
      qv::loadMesh(dir.write("degenerate.off", "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n5 5 5\n"
                                               "3 0 1 2\n3 0 0 1\n2 1 2\n"));
  EXPECT_EQ(m.mesh->n_faces(), 1u);
  EXPECT_EQ(m.droppedFaces, 2u);
  EXPECT_TRUE(hasWarning(m, "2 faces were dropped: they have fewer than 3 distinct vertices"));
  EXPECT_TRUE(hasWarning(m, "1 vertex is not used by any face"));
}

TEST(MeshLoading, UppercaseExtensionAndSupportedList) {
  TempDir dir;
  EXPECT_EQ(qv::loadMesh(dir.write("CUBE.OBJ", qvtest::kCubeObj)).format, "obj");
  EXPECT_TRUE(qv::isSupportedMeshExtension("om"));
  EXPECT_FALSE(qv::isSupportedMeshExtension("xyz"));
  EXPECT_EQ(qv::meshFileFilter(),
            "*.obj *.off *.ply *.stl *.om *.vtp *.vtk *.vtu *.vti *.vts *.vtr *.pvtu *.pvtp "
            "*.pvts *.pvti *.pvtr *.vtm");
  EXPECT_EQ(qv::supportedMeshExtensions().size(), 17u);
  // Written: not the legacy .vtk, nor the structured, parallel or multiblock kinds.
  EXPECT_EQ(qv::writableMeshFileFilter(), "*.obj *.off *.ply *.stl *.om *.vtp *.vtu");
  EXPECT_TRUE(qv::isWritableMeshExtension("vtp"));
  EXPECT_TRUE(qv::isWritableMeshExtension("vtu"));
  EXPECT_FALSE(qv::isWritableMeshExtension("vtk"));
  EXPECT_FALSE(qv::isWritableMeshExtension("pvtu"));
}

TEST(MeshLoading, ConcurrentLoadsAndSavesGiveTheRightMeshes) {
  // The GUI loads on worker threads while it may save on its own thread.
  TempDir dir;
  const std::vector<std::pair<std::string, std::size_t>> files = {
      {dir.write("c.obj", qvtest::kCubeObj), 6},
      {dir.write("c.off", qvtest::kCubeOff), 6},
      {dir.write("c.ply", qvtest::kCubePly), 6},
      {dir.write("t.ply", qvtest::binaryPlyTetrahedron(true)), 4},
      {dir.write("c.stl", qvtest::binaryStl(qvtest::cubeTriangles())), 12}};
  std::atomic<int> wrong{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 10; ++i) {
        const auto& [path, faces] = files[static_cast<std::size_t>(t + i) % files.size()];
        try {
          if (qv::loadMesh(path).mesh->n_faces() != faces) {
            ++wrong;
          }
          qv::saveMesh(qvtest::makeCube(), dir.file("out" + std::to_string(t) + ".ply"));
        } catch (const std::exception&) {
          ++wrong;
        }
      }
    });
  }
  for (std::thread& th : threads) {
    th.join();
  }
  EXPECT_EQ(wrong.load(), 0);
}

// Issue 15: a long PLY triangle strip (longer than the reader's window, so
// its trimming is exercised) becomes triangles that all keep the strip's
// orientation, and the surface is one sheet with one boundary.
TEST(MeshLoading, ALongPlyTriangleStripKeepsItsOrientationThroughout) {
  TempDir dir;
  const int columns = 150; // a 2 x 150 ribbon: 298 triangles from one strip
  std::string ply = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(2 * columns) +
                    "\nproperty float x\nproperty float y\nproperty float z\n"
                    "element tristrips 1\nproperty list int int vertex_indices\nend_header\n";
  for (int i = 0; i < 2 * columns; ++i) {
    ply += std::to_string(i / 2) + " " + std::to_string(i % 2) + " 0\n";
  }
  ply += std::to_string(2 * columns);
  for (int i = 0; i < 2 * columns; ++i) {
    ply += " " + std::to_string(i);
  }
  ply += "\n";
  const std::string path = dir.write("ribbon.ply", ply);
  const qv::LoadedMesh m = qv::loadMesh(path);
  const qv::MeshInfo info = qv::computeMeshInfo(m);
  EXPECT_EQ(info.faces, static_cast<std::size_t>(2 * columns - 2));
  EXPECT_EQ(info.boundaryLoops, 1u);
  EXPECT_EQ(info.nonManifoldVertices, 0u);
  EXPECT_EQ(m.duplicatedVertices, 0u);
  for (const auto fh : m.mesh->faces()) {
    std::vector<glm::dvec3> p;
    for (const auto vh : m.mesh->fv_range(fh)) {
      const auto& q = m.mesh->point(vh);
      p.emplace_back(q[0], q[1], q[2]);
    }
    ASSERT_EQ(p.size(), 3u);
    EXPECT_LT(glm::cross(p[1] - p[0], p[2] - p[0]).z, 0.0) << "face " << fh.idx();
  }
}
