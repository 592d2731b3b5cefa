// SPDX-License-Identifier: BSD-3-Clause
// buildTriangleMesh (the O(n) halfedge build the loader uses for plain
// triangle meshes) against OpenMesh's add_face on the same input: the same
// vertices, faces in the same order with the same corners, the same edges,
// boundaries and one-rings; and a refusal for everything it does not handle.
// Then the loader: a binary PLY (the direct build) and an OBJ (OpenMesh's
// reader) of the same mesh load to the same mesh.
#include "MeshFiles.h"
#include "TestShapes.h"
#include "mesh/MeshBridge.h"
#include "mesh/Primitives.h"
#include "mesh/TriangleMeshBuilder.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshWriter.h"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <gtest/gtest.h>
#include <set>
#include <vector>

namespace {
using qv::PolyMesh;

struct Arrays {
  std::vector<float> points;
  std::vector<std::uint32_t> tris;
};

Arrays arraysOf(PolyMesh m) {
  m.triangulate();
  Arrays a;
  for (const auto vh : m.vertices()) {
    const auto& p = m.point(vh);
    a.points.insert(a.points.end(), {p[0], p[1], p[2]});
  }
  for (const auto fh : m.faces()) {
    for (const auto vh : m.fv_range(fh)) {
      a.tris.push_back(static_cast<std::uint32_t>(vh.idx()));
    }
  }
  return a;
}

PolyMesh byAddFace(const Arrays& a) {
  PolyMesh m;
  for (std::size_t i = 0; i < a.points.size() / 3; ++i) {
    m.add_vertex(PolyMesh::Point(a.points[3 * i], a.points[3 * i + 1], a.points[3 * i + 2]));
  }
  for (std::size_t f = 0; f < a.tris.size() / 3; ++f) {
    using VH = PolyMesh::VertexHandle;
    m.add_face(VH(static_cast<int>(a.tris[3 * f])), VH(static_cast<int>(a.tris[3 * f + 1])),
               VH(static_cast<int>(a.tris[3 * f + 2])));
  }
  return m;
}

bool direct(const Arrays& a, PolyMesh& m) {
  return qv::buildTriangleMesh(a.points.data(), a.points.size() / 3, a.tris.data(),
                               a.tris.size() / 3, m);
}

std::vector<int> corners(const PolyMesh& m, PolyMesh::FaceHandle f) {
  std::vector<int> c;
  for (const auto vh : m.fv_range(f)) {
    c.push_back(vh.idx());
  }
  return c;
}

void expectSameMesh(const PolyMesh& want, const PolyMesh& got) {
  ASSERT_EQ(got.n_vertices(), want.n_vertices());
  ASSERT_EQ(got.n_faces(), want.n_faces());
  ASSERT_EQ(got.n_edges(), want.n_edges());
  for (const auto fh : want.faces()) {
    ASSERT_EQ(corners(got, fh), corners(want, fh)) << "face " << fh.idx();
  }
  for (const auto vh : want.vertices()) {
    ASSERT_EQ(got.point(vh), want.point(vh));
    ASSERT_EQ(got.is_boundary(vh), want.is_boundary(vh)) << "vertex " << vh.idx();
    std::set<int> a, b;
    for (const auto n : want.vv_range(vh)) {
      a.insert(n.idx());
    }
    for (const auto n : got.vv_range(vh)) {
      b.insert(n.idx());
    }
    ASSERT_EQ(b, a) << "one-ring of vertex " << vh.idx();
  }
  std::size_t boundaryWant = 0, boundaryGot = 0;
  for (const auto eh : want.edges()) {
    boundaryWant += want.is_boundary(eh) ? 1 : 0;
  }
  for (const auto eh : got.edges()) {
    boundaryGot += got.is_boundary(eh) ? 1 : 0;
    const auto h = got.halfedge_handle(eh, 0);
    ASSERT_EQ(got.from_vertex_handle(got.opposite_halfedge_handle(h)), got.to_vertex_handle(h));
  }
  EXPECT_EQ(boundaryGot, boundaryWant);
}

TEST(TriangleBuilder, ClosedOpenAndPoledMeshesEqualAddFace) {
  const PolyMesh inputs[] = {
      qvtest::makeTorus(40, 20, 1.0, 0.3), qvtest::makeOpenCylinder(30, 8, 1.0, 2.0),
      qvtest::makeSphere(24, 12, 1.0), qv::makeTrefoilKnot(60, 8), qvtest::makeCube()};
  for (const PolyMesh& input : inputs) {
    const Arrays a = arraysOf(input);
    PolyMesh got;
    ASSERT_TRUE(direct(a, got));
    expectSameMesh(byAddFace(a), got);
    // Normals computed on both agree (summation order may differ).
    PolyMesh want = byAddFace(a);
    qv::computeNormals(want);
    qv::computeNormals(got);
    for (const auto vh : want.vertices()) {
      EXPECT_LT((want.normal(vh) - got.normal(vh)).norm(), 1e-5f);
    }
  }
}

TEST(TriangleBuilder, RefusesWhatItDoesNotHandle) {
  const std::vector<float> pts = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 0, -1, 0, 2, 2, 2};
  struct Case {
    const char* what;
    std::vector<std::uint32_t> tris;
  };
  const Case cases[] = {
      {"an edge of three triangles", {0, 1, 2, 1, 0, 3, 0, 1, 4}},
      {"two triangles against each other's orientation", {0, 1, 2, 0, 1, 3}},
      {"two fans at one vertex (a bowtie)", {0, 1, 2, 0, 5, 6}},
      {"a repeated corner", {0, 0, 1}},
      {"an index out of range", {0, 1, 7}},
  };
  for (const Case& c : cases) {
    PolyMesh m;
    EXPECT_FALSE(
        qv::buildTriangleMesh(pts.data(), pts.size() / 3, c.tris.data(), c.tris.size() / 3, m))
        << c.what;
    EXPECT_EQ(m.n_faces(), 0u) << c.what;
  }
}

TEST(TriangleBuilder, LoaderGivesTheSameMeshFromPlyAndFromObj) {
  qvtest::TempDir dir;
  PolyMesh torus = qvtest::makeTorus(64, 24, 1.0, 0.35);
  torus.triangulate();
  for (const char* ext : {"ply", "stl"}) {
    SCOPED_TRACE(ext);
    const std::string fast = dir.file(std::string("torus.") + ext);
    const std::string slow = dir.file("torus.obj");
    qv::saveMesh(torus, fast);
    qv::saveMesh(torus, slow);
    const qv::LoadedMesh a = qv::loadMesh(fast); // the direct build
    const qv::LoadedMesh b = qv::loadMesh(slow); // OpenMesh's OBJ reader and add_face
    EXPECT_EQ(a.warnings, b.warnings);
    if (std::string(ext) == "ply") {
      expectSameMesh(*b.mesh, *a.mesh);
    } else { // STL numbers vertices by first appearance
      EXPECT_EQ(a.mesh->n_vertices(), b.mesh->n_vertices());
      EXPECT_EQ(a.mesh->n_edges(), b.mesh->n_edges());
      EXPECT_EQ(a.mesh->n_faces(), b.mesh->n_faces());
    }
    EXPECT_TRUE(a.mesh->has_vertex_normals());
  }
}

} // namespace
