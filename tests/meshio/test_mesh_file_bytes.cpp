// SPDX-License-Identifier: BSD-3-Clause
// scanMeshFile reads a binary STL a chunk at a time (meshio/MeshFileBytes.h):
// the scan must be the one parseMeshBytes gives for the whole file, across
// chunk boundaries, and a problem must name the same triangle.
#include "MeshFiles.h"
#include "meshio/MeshFileBytes.h"
#include "meshio/MeshFormats.h"
#include "meshio/MeshLoadError.h"
#include "meshio/formats/MeshFormatError.h"
#include "meshio/formats/StlParser.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <string>
#include <vector>

namespace {

using qvtest::Triangle;

// A grid of w x h cells, two triangles each, sharing corners: well over one
// 20,000-record chunk, so chunk boundaries fall between triangles that
// share vertices.
std::vector<Triangle> grid(int w, int h) {
  std::vector<Triangle> out;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      auto z = [](int x, int y) {
        return 0.01f * float((x * 7 + y * 3) % 11);
      };
      const float x0 = float(i), x1 = float(i + 1), y0 = float(j), y1 = float(j + 1);
      const float a = z(i, j), b = z(i + 1, j), c = z(i + 1, j + 1), d = z(i, j + 1);
      out.push_back({x0, y0, a, x1, y0, b, x1, y1, c});
      out.push_back({x0, y0, a, x1, y1, c, x0, y1, d});
    }
  }
  return out;
}

std::string refusal(const std::function<void()>& read) {
  try {
    read();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(MeshFileBytes, AChunkedBinaryStlScansAsTheWholeFile) {
  const qvtest::TempDir dir;
  std::vector<Triangle> tris = grid(150, 160); // 48,000 triangles: three chunks
  tris.push_back({0, 0, 0, 0, 0, 0, 1, 1, 1}); // a degenerate one, in the last chunk
  const std::string bytes = qvtest::binaryStl(tris);
  const std::string path = dir.write("grid.stl", bytes);
  const qv::MeshFileScan whole = qv::parseMeshBytes("stl", bytes);
  const qv::MeshFileScan chunked = qv::scanMeshFile(path, "stl");
  EXPECT_EQ(chunked.arrays.points, whole.arrays.points);
  EXPECT_EQ(chunked.arrays.faceIndices, whole.arrays.faceIndices);
  EXPECT_EQ(chunked.vertices, whole.vertices);
  EXPECT_EQ(chunked.faces, tris.size());
  EXPECT_EQ(chunked.degenerateFaces, 1u);
  EXPECT_EQ(chunked.unreferencedVertices, whole.unreferencedVertices);
  EXPECT_EQ(chunked.detail, "binary STL");
  // The corners merged into the grid's points, and the degenerate triangle's
  // (1 1 1), which no other face uses.
  EXPECT_EQ(chunked.vertices, 151u * 161u + 1u);
  EXPECT_EQ(chunked.unreferencedVertices, std::optional<std::size_t>(1));
}

TEST(MeshFileBytes, AProblemInALaterChunkNamesItsTriangle) {
  const qvtest::TempDir dir;
  std::vector<Triangle> tris = grid(150, 100); // 30,000 triangles
  tris[25001][4] = std::numeric_limits<float>::quiet_NaN();
  const std::string bytes = qvtest::binaryStl(tris);
  const std::string path = dir.write("nan.stl", bytes);
  const std::string chunked = refusal([&] { qv::scanMeshFile(path, "stl"); });
  EXPECT_NE(chunked.find("triangle 25001 has a non-finite coordinate (nan)"), std::string::npos)
      << chunked;
  EXPECT_EQ(chunked, refusal([&] { qv::parseMeshBytes("stl", bytes); }));
}

TEST(MeshFileBytes, WhatIsNotABinaryStlIsReadWhole) {
  const qvtest::TempDir dir;
  const std::vector<Triangle> cube = qvtest::cubeTriangles();
  const std::string ascii = qvtest::asciiStl(cube);
  const qv::MeshFileScan a = qv::scanMeshFile(dir.write("cube.stl", ascii), "stl");
  EXPECT_EQ(a.detail, "ASCII STL");
  EXPECT_EQ(a.vertices, 8u);
  // A binary STL one byte short: the whole-file parser's message.
  const std::string cut = qvtest::binaryStl(cube).substr(0, 84 + 50 * 12 - 1);
  const std::string path = dir.write("cut.stl", cut);
  const std::string problem = refusal([&] { qv::scanMeshFile(path, "stl"); });
  EXPECT_NE(problem.find("declares 12 triangles"), std::string::npos) << problem;
  EXPECT_EQ(problem, refusal([&] { qv::parseMeshBytes("stl", cut); }));
}

TEST(MeshFileBytes, AStreamTakesWholeRecordsUpToItsCount) {
  const std::string bytes = qvtest::binaryStl(qvtest::cubeTriangles());
  const std::string_view records = std::string_view(bytes).substr(84);
  {
    qv::BinaryStlStream stream(12);
    EXPECT_THROW(stream.add(records.substr(0, 49)), qv::MeshFormatError); // not whole
  }
  {
    qv::BinaryStlStream stream(11);
    EXPECT_THROW(stream.add(records), qv::MeshFormatError); // past the count
  }
  {
    qv::BinaryStlStream stream(12);
    stream.add(records.substr(0, 50 * 5));
    EXPECT_THROW(stream.finish(), qv::MeshFormatError); // 5 of 12
  }
  qv::BinaryStlStream stream(12);
  stream.add(records.substr(0, 50 * 5));
  stream.add(records.substr(50 * 5));
  EXPECT_EQ(stream.finish().vertices, 8u);
  EXPECT_EQ(qv::binaryStlTriangles(bytes, bytes.size()), std::optional<std::size_t>(12));
  EXPECT_EQ(qv::binaryStlTriangles(bytes, bytes.size() + 1), std::nullopt);
}

} // namespace
