// SPDX-License-Identifier: BSD-3-Clause
// An ASCII OFF is parsed once into flat arrays, as PLY is (OffParser.cpp):
// a triangle OFF goes to the direct build and is drawn before it, anything
// else reaches OpenMesh as the arrays' PLY copy. Either way the mesh must be
// what OpenMesh's own OFF reader makes of a well-formed file: the same
// vertices, faces in order, colours and (file) normals.
#include "MeshFiles.h"
#include "mesh/OpenMeshQuiet.h"
#include "meshio/MeshLoader.h"

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <gtest/gtest.h>
#include <string>

namespace {

using qvtest::TempDir;

void expectAsOpenMeshReadsIt(const std::string& name, const std::string& text, bool drawable) {
  SCOPED_TRACE(name);
  TempDir dir;
  const std::string path = dir.write(name, text);
  EXPECT_EQ(qv::readMeshDraft(path).drawable(), drawable);
  const qv::LoadedMesh ours = qv::loadMesh(path);
  qv::PolyMesh theirs;
  theirs.request_vertex_normals();
  theirs.request_vertex_colors();
  OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal;
  opt += OpenMesh::IO::Options::VertexColor;
  {
    qv::OpenMeshQuiet quiet;
    ASSERT_TRUE(OpenMesh::IO::read_mesh(theirs, path, opt));
  }
  const qv::PolyMesh& m = *ours.mesh;
  ASSERT_EQ(m.n_vertices(), theirs.n_vertices());
  ASSERT_EQ(m.n_faces(), theirs.n_faces());
  EXPECT_EQ(ours.normalsFromFile, opt.check(OpenMesh::IO::Options::VertexNormal));
  EXPECT_EQ(ours.colorsFromFile, opt.check(OpenMesh::IO::Options::VertexColor));
  for (const auto vh : m.vertices()) {
    ASSERT_EQ(m.point(vh), theirs.point(vh)) << vh.idx();
    if (ours.colorsFromFile) {
      ASSERT_EQ(m.color(vh), theirs.color(vh)) << vh.idx();
    }
    if (ours.normalsFromFile) {
      const auto n = theirs.normal(vh);
      ASSERT_NEAR((m.normal(vh) - n / n.norm()).norm(), 0.0f, 1e-6f) << vh.idx();
    }
  }
  ASSERT_EQ(qvtest::faceVertexLists(m), qvtest::faceVertexLists(theirs));
}

TEST(OffArrays, TheArraysMakeWhatOpenMeshsOffReaderMakes) {
  // (OpenMesh's reader stumbles over kCubeOff's comments: the cube without.)
  expectAsOpenMeshReadsIt("cube.off",
                          "OFF\n8 6 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
                          "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n",
                          false); // quads
  expectAsOpenMeshReadsIt("strip.off",
                          "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n2 1 0\n"
                          "3 0 1 2\n3 1 3 2\n3 1 4 3\n",
                          true);
  expectAsOpenMeshReadsIt("coff.off",
                          "COFF\n4 2 0\n0 0 0 255 0 0\n1 0 0 0 128 0\n0 1 0 0 0 255\n"
                          "1 1 0 10 20 30\n3 0 1 2\n3 1 3 2\n",
                          true);
  expectAsOpenMeshReadsIt("coff-float.off",
                          "COFF\n3 1 0\n0 0 0 1.0 0.5 0.25\n1 0 0 0.1 0.2 0.3\n"
                          "0 1 0 0.0 0.0 1.0\n3 0 1 2\n",
                          true);
  expectAsOpenMeshReadsIt(
      "noff.off", "NOFF\n3 1 0\n0 0 0 0 0 2\n1 0 0 0 0.6 0.8\n0 1 0 0 0 1\n3 0 1 2\n", true);
  // Drawn from the arrays first; the build refuses the edge of three faces
  // and OpenMesh re-adds one on copies, as its own reader does.
  expectAsOpenMeshReadsIt("fin.off", qvtest::kFinOff, true);
}

} // namespace
