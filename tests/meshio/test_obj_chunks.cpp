// SPDX-License-Identifier: BSD-3-Clause
// The common OBJ is read in parallel chunks into flat arrays
// (meshio/formats/ObjChunks.h); every other file by the line-by-line reader,
// whose canonical copy OpenMesh's OBJ reader reads. Both must make the same
// mesh of a file the chunks take (points, faces in order, normals, colours,
// warnings), whatever the number of chunks, and the chunks must take the
// common file, or its speed is lost without a test noticing.
#include "MeshFiles.h"
#include "PublicMeshes.h"
#include "fileio/FileBytes.h"
#include "meshio/MeshLoader.h"
#include "meshio/formats/ObjChunks.h"
#include "meshio/formats/ObjParser.h"
#include "meshio/formats/TextScan.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <string>

namespace {

using qvtest::TempDir;

// The file as the line-by-line reader and OpenMesh's OBJ reader make it.
qv::LoadedMesh loadByLines(const std::string& path, const std::string& bytes) {
  qv::MeshDraft d;
  d.file = path;
  d.format = "obj";
  d.scan = qv::parseObjLines(qv::checkedText(bytes, "OBJ"));
  EXPECT_FALSE(d.scan.canonical.empty());
  return qv::buildLoadedMesh(std::move(d));
}

void expectSameMesh(const qv::LoadedMesh& a, const qv::LoadedMesh& b) {
  const qv::PolyMesh& m = *a.mesh;
  const qv::PolyMesh& n = *b.mesh;
  ASSERT_EQ(m.n_vertices(), n.n_vertices());
  ASSERT_EQ(m.n_faces(), n.n_faces());
  EXPECT_EQ(a.normalsFromFile, b.normalsFromFile);
  EXPECT_EQ(a.colorsFromFile, b.colorsFromFile);
  EXPECT_EQ(a.warnings, b.warnings);
  EXPECT_EQ(a.fileVertices, b.fileVertices);
  EXPECT_EQ(a.fileFaces, b.fileFaces);
  EXPECT_EQ(a.droppedFaces, b.droppedFaces);
  EXPECT_EQ(a.nonManifoldFaces, b.nonManifoldFaces);
  for (const auto vh : m.vertices()) {
    ASSERT_EQ(m.point(vh), n.point(vh)) << vh.idx();
    ASSERT_NEAR((m.normal(vh) - n.normal(vh)).norm(), 0.0f, 1e-5f) << vh.idx();
    if (a.colorsFromFile) {
      ASSERT_EQ(m.color(vh), n.color(vh)) << vh.idx();
    }
  }
  ASSERT_EQ(qvtest::faceVertexLists(m), qvtest::faceVertexLists(n));
}

// Loads `text` both ways and compares; `chunked` says whether the chunks
// must take it.
void expectBothWaysAlike(const std::string& name, const std::string& text, bool chunked = true) {
  SCOPED_TRACE(name);
  TempDir dir;
  const std::string path = dir.write(name, text);
  const qv::MeshFileScan scan = qv::parseObj(text);
  EXPECT_EQ(scan.canonical.empty(), chunked) << "the chunks " << (chunked ? "refused" : "took");
  const qv::LoadedMesh viaChunks = qv::loadMesh(path);
  const qv::LoadedMesh viaLines = loadByLines(path, text);
  expectSameMesh(viaChunks, viaLines);
}

TEST(ObjChunks, NormalsThroughCornersTheLastCornerWinning) {
  // Vertex 1 is given normal 1, then normal 2: OpenMesh keeps the last.
  expectBothWaysAlike("normals.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                     "vn 0 0 1\nvn 0 0.6 0.8\nvn 0 0 2\n"
                                     "vt 0 0\nvt 1 1\n"
                                     "f 1/1/1 2/2/1 3/1/1\nf 2/2/2 4/1/3 3//3\n");
}

TEST(ObjChunks, ColoursOnEveryVertexCastAsOpenMeshCastsThem) {
  expectBothWaysAlike("colours.obj", "v 0 0 0 1 0 0\nv 1 0 0 0.5 0.25 0.999\n"
                                     "v 0 1 0 -1 2 0.3333\nv 5 5 5 0.2 0.2 0.2\n"
                                     "f 1 2 3\n");
}

TEST(ObjChunks, QuadsRelativeReferencesAndSilentStatements) {
  expectBothWaysAlike("cube.obj", qvtest::kCubeObj);
  expectBothWaysAlike("crlf.obj", "# comment\r\no x\r\nv 0 0 0\r\nv 1 0 0 # c\r\nv 0 1 0\r\n"
                                  "g part\r\ns 1\r\nf -3 -2 -1\r\n");
}

TEST(ObjChunks, ANonManifoldFinGoesToOpenMeshFromTheArrays) {
  // Three triangles on one edge: the direct build refuses it, OpenMesh
  // re-adds one on copies, from the arrays' PLY copy in one case and from
  // the OBJ copy in the other.
  expectBothWaysAlike("fin.obj", "v 0 0 0\nv 1 0 0\nv 0.5 1 0\nv 0.5 -1 0\nv 0.5 0 1\n"
                                 "f 1 2 3\nf 2 1 4\nf 1 2 5\n");
}

TEST(ObjChunks, WhatTheReaderWouldReportIsLeftToIt) {
  // Each has a warning or an error of its own, with a line number.
  for (const char* text : {
           "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nf 1 2 3\n",   // an element
           "v 0 0 0\nv 1 0 0\nv 0 1 0\nfoo bar\nf 1 2 3\n", // unknown statement
           "v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",    // some colours
           "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2 3\n",        // a repeated corner
           "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\nf 1 2 3\n",   // two corners
       }) {
    SCOPED_TRACE(text);
    EXPECT_FALSE(qv::parseObjChunks(text).has_value());
    expectBothWaysAlike("left.obj", text, false);
  }
  for (const char* text : {
           "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",    // out of range
           "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 2 3\n",   // before the first
           "v 0 0 0\nv 1 0 0\nv 0 x 0\nf 1 2 3\n",    // not a number
           "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2 3\n",  // no texture coordinates
           "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",    // index 0
           "v 0 0 0\nv 1 0 0\nv 0 1 0 \\\nf 1 2 3\n", // a continuation
       }) {
    SCOPED_TRACE(text);
    EXPECT_FALSE(qv::parseObjChunks(text).has_value());
    std::string lines, chunks;
    try {
      qv::parseObjLines(text);
    } catch (const qv::MeshFormatError& e) {
      lines = e.what();
    }
    try {
      qv::parseObj(text);
    } catch (const qv::MeshFormatError& e) {
      chunks = e.what();
    }
    EXPECT_FALSE(lines.empty());
    EXPECT_EQ(chunks, lines);
  }
}

// A strip of quads and triangles long enough to cut into several chunks,
// with relative references that reach back across a cut.
std::string longStrip(int cells) {
  std::string s;
  for (int i = 0; i <= cells; ++i) {
    s += "v " + std::to_string(i) + " 0 " + std::to_string(i % 3) + "\n";
    s += "v " + std::to_string(i) + " 1 0.5\n";
    s += "vn 0 0 1\nvt 0." + std::to_string(i % 10) + " 0\n";
    if (i == 0) {
      continue;
    }
    if (i % 5 == 0) { // a quad, relative
      s += "f -4/-2/-2 -2/-1/-1 -1//-1 -3//-2\n";
    } else {
      const int a = 2 * i - 1, b = 2 * i + 1;
      s += "f " + std::to_string(a) + "//" + std::to_string(i) + " " + std::to_string(b) + " " +
           std::to_string(b + 1) + "//" + std::to_string(i + 1) + "\n";
      s += "f " + std::to_string(a) + " " + std::to_string(b + 1) + " " + std::to_string(a + 1) +
           "\n";
    }
  }
  return s;
}

TEST(ObjChunks, AnyNumberOfChunksReadsTheSameArrays) {
  const std::string text = longStrip(4000);
  const auto one = qv::parseObjChunks(text, 1);
  ASSERT_TRUE(one.has_value());
  EXPECT_FALSE(one->arrays.allTriangles());
  for (int threads : {2, 3, 7}) {
    SCOPED_TRACE(threads);
    const auto many = qv::parseObjChunks(text, threads);
    ASSERT_TRUE(many.has_value());
    EXPECT_EQ(many->arrays.points, one->arrays.points);
    EXPECT_EQ(many->arrays.normals, one->arrays.normals);
    EXPECT_EQ(many->arrays.faceIndices, one->arrays.faceIndices);
    EXPECT_EQ(many->arrays.faceOffsets, one->arrays.faceOffsets);
    EXPECT_EQ(many->normalFilled, one->normalFilled);
    EXPECT_EQ(many->faces, one->faces);
    EXPECT_EQ(many->unreferencedVertices, one->unreferencedVertices);
  }
  expectBothWaysAlike("strip.obj", text);
}

TEST(ObjChunks, ATriangleObjIsDrawnBeforeItsBuild) {
  TempDir dir;
  const std::string path =
      dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
  const qv::MeshDraft d = qv::readMeshDraft(path);
  EXPECT_TRUE(d.drawable());
  EXPECT_TRUE(qv::buildLoadedMesh(d).matchesDraft);
}

TEST(ObjChunks, ThePublicObjFilesLoadAlikeBothWays) {
  if (!std::filesystem::is_directory(qvtest::publicMeshDir())) {
    GTEST_SKIP() << "no " << qvtest::publicMeshDir() << ": the public meshes are not here";
  }
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(qvtest::publicMeshDir())) {
    if (entry.path().extension() != ".obj") {
      continue;
    }
    SCOPED_TRACE(entry.path().string());
    const std::string bytes = qv::readFileBytes(entry.path().string());
    const qv::LoadedMesh viaChunks = qv::loadMesh(entry.path().string());
    const qv::LoadedMesh viaLines = loadByLines(entry.path().string(), bytes);
    expectSameMesh(viaChunks, viaLines);
    ++n;
  }
  EXPECT_GT(n, 0);
}

} // namespace
