// SPDX-License-Identifier: BSD-3-Clause
// The common binary PLY layout (meshio/formats/PlyCommonLayout.h) is read by
// plain loads; every other layout by the general reader. The same mesh
// written both ways must give the same scan, and a file either reader refuses
// must be refused with the same message, so the fast reader can never accept
// what the general one would not, nor read it differently.
#include "MeshFiles.h"
#include "meshio/MeshFormats.h"
#include "meshio/formats/ArrayFaceCounts.h"
#include "meshio/formats/MeshFormatError.h"

#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <limits>
#include <string>
#include <vector>

namespace {

using qvtest::Bytes;

struct Layout {
  bool bigEndian = false; // the general reader takes big-endian files
  bool intCount = false;  // an int face count: the general reader's too
  bool unsignedIndices = false;
  bool normals = false;
  bool colors = false;
  bool alpha = false;
  bool normalsFirst = false; // nx ny nz before x y z
  bool extraVertexField = false;
};

struct TestMesh {
  std::vector<float> points, normals;
  std::vector<unsigned char> colors;
  std::vector<std::vector<std::int64_t>> faces;
};

// A strip of 2n triangles, plus a vertex no face uses and, optionally, a face
// that lists a vertex twice.
TestMesh strip(int n, bool degenerate) {
  TestMesh m;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j < 2; ++j) {
      m.points.insert(m.points.end(), {float(i), float(j), 0.25f * float(i % 3)});
      m.normals.insert(m.normals.end(), {0.0f, 0.6f, 0.8f});
      m.colors.insert(m.colors.end(), {static_cast<unsigned char>(i % 256),
                                       static_cast<unsigned char>(j * 200), 7});
    }
  }
  for (int i = 0; i < n; ++i) {
    const std::int64_t a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
    m.faces.push_back({a, c, b});
    m.faces.push_back({b, c, d});
  }
  m.points.insert(m.points.end(), {-5, -5, -5}); // unused
  m.normals.insert(m.normals.end(), {1, 0, 0});
  m.colors.insert(m.colors.end(), {1, 2, 3});
  if (degenerate) {
    m.faces.push_back({0, 2, 0});
  }
  return m;
}

std::string ply(const TestMesh& m, const Layout& l) {
  const std::size_t nv = m.points.size() / 3;
  Bytes b(l.bigEndian);
  std::string h = std::string("ply\nformat ") +
                  (l.bigEndian ? "binary_big_endian" : "binary_little_endian") + " 1.0\n";
  h += "element vertex " + std::to_string(nv) + "\n";
  const char* pos = "property float x\nproperty float y\nproperty float z\n";
  const char* nrm = "property float nx\nproperty float ny\nproperty float nz\n";
  if (l.normalsFirst && l.normals) {
    h += nrm;
  }
  h += pos;
  if (!l.normalsFirst && l.normals) {
    h += nrm;
  }
  if (l.colors) {
    h += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    if (l.alpha) {
      h += "property uchar alpha\n";
    }
  }
  if (l.extraVertexField) {
    h += "property float quality\n";
  }
  h += "element face " + std::to_string(m.faces.size()) + "\n";
  h += std::string("property list ") + (l.intCount ? "int" : "uchar") +
       (l.unsignedIndices ? " uint" : " int") + " vertex_indices\nend_header\n";
  b.text(h);
  for (std::size_t v = 0; v < nv; ++v) {
    auto normal = [&] {
      for (int c = 0; c < 3; ++c) {
        b.f32(m.normals[3 * v + c]);
      }
    };
    if (l.normalsFirst && l.normals) {
      normal();
    }
    for (int c = 0; c < 3; ++c) {
      b.f32(m.points[3 * v + c]);
    }
    if (!l.normalsFirst && l.normals) {
      normal();
    }
    if (l.colors) {
      for (int c = 0; c < 3; ++c) {
        b.u8(m.colors[3 * v + c]);
      }
      if (l.alpha) {
        b.u8(255);
      }
    }
    if (l.extraVertexField) {
      b.f32(0.5f);
    }
  }
  for (const auto& f : m.faces) {
    if (l.intCount) {
      b.i32(static_cast<std::int32_t>(f.size()));
    } else {
      b.u8(static_cast<std::uint8_t>(f.size()));
    }
    for (const std::int64_t i : f) {
      b.u32(static_cast<std::uint32_t>(i));
    }
  }
  return b.str();
}

// What the loader takes from a scan, for comparison.
void expectSameScan(const qv::MeshFileScan& a, const qv::MeshFileScan& b) {
  EXPECT_EQ(a.arrays.points, b.arrays.points);
  EXPECT_EQ(a.arrays.normals, b.arrays.normals);
  EXPECT_EQ(a.arrays.colors, b.arrays.colors);
  EXPECT_EQ(a.arrays.faceIndices, b.arrays.faceIndices);
  EXPECT_EQ(a.arrays.faceOffsets, b.arrays.faceOffsets);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.faces, b.faces);
  EXPECT_EQ(a.degenerateFaces, b.degenerateFaces);
  EXPECT_EQ(a.unreferencedVertices, b.unreferencedVertices);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.colors, b.colors);
  EXPECT_EQ(a.fields.size(), b.fields.size());
  EXPECT_EQ(a.warnings, b.warnings);
}

std::string refusal(const std::string& bytes) {
  try {
    qv::parseMeshBytes("ply", bytes);
  } catch (const qv::MeshFormatError& e) {
    return e.what();
  }
  return "";
}

TEST(PlyLayouts, TheCommonLayoutReadsAsTheGeneralReaderReadsIt) {
  for (const bool degenerate : {false, true}) {
    const TestMesh m = strip(40, degenerate);
    for (int bits = 0; bits < 16; ++bits) {
      Layout common;
      common.normals = (bits & 1) != 0;
      common.colors = (bits & 2) != 0;
      common.alpha = common.colors && (bits & 4) != 0;
      common.normalsFirst = common.normals && (bits & 8) != 0;
      common.unsignedIndices = (bits & 4) != 0;
      for (const auto& general :
           {std::function<void(Layout&)>([](Layout& l) { l.bigEndian = true; }),
            std::function<void(Layout&)>([](Layout& l) { l.intCount = true; })}) {
        Layout other = common;
        general(other);
        SCOPED_TRACE("layout bits " + std::to_string(bits) +
                     (other.bigEndian ? " against big-endian" : " against an int count") +
                     (degenerate ? ", with a degenerate face" : ""));
        const qv::MeshFileScan fast = qv::parseMeshBytes("ply", ply(m, common));
        const qv::MeshFileScan slow = qv::parseMeshBytes("ply", ply(m, other));
        expectSameScan(fast, slow);
        EXPECT_EQ(fast.degenerateFaces, degenerate ? 1u : 0u);
        EXPECT_EQ(fast.unreferencedVertices, std::optional<std::size_t>(1));
        EXPECT_EQ(fast.arrays.faceCount(), m.faces.size());
      }
    }
  }
}

TEST(PlyLayouts, WhatTheCommonLayoutCannotHoldStillLoads) {
  TestMesh m = strip(10, false);
  Layout extra;
  extra.extraVertexField = true; // a field: the general reader keeps it
  const qv::MeshFileScan withField = qv::parseMeshBytes("ply", ply(m, extra));
  ASSERT_EQ(withField.fields.size(), 1u);
  EXPECT_EQ(withField.fields[0].name, "quality");
  EXPECT_EQ(withField.fields[0].values.size(), m.points.size() / 3);

  m.faces.push_back({0, 1, 3, 2}); // a quad among the triangles
  const qv::MeshFileScan quad = qv::parseMeshBytes("ply", ply(m, Layout{}));
  EXPECT_FALSE(quad.arrays.allTriangles());
  EXPECT_EQ(quad.arrays.faceCount(), m.faces.size());
  EXPECT_EQ(quad.arrays.faceSize(m.faces.size() - 1), 4u);
}

TEST(PlyLayouts, AFileTheReadersRefuseGetsOneMessageFromBoth) {
  struct Case {
    const char* what;
    std::function<void(TestMesh&)> spoil;
    const char* expected;
  };
  const std::vector<Case> cases = {
      {"a NaN coordinate", [](TestMesh& m) { m.points[7] = std::nanf(""); }, "vertex 2"},
      {"an infinite normal",
       [](TestMesh& m) { m.normals[4] = std::numeric_limits<float>::infinity(); }, "vertex 1"},
      {"an index past the vertices", [](TestMesh& m) { m.faces[5][1] = 1000; }, "face 5"},
      {"a negative index", [](TestMesh& m) { m.faces[3][2] = -1; }, "face 3"},
  };
  for (const Case& c : cases) {
    TestMesh m = strip(10, false);
    c.spoil(m);
    Layout common;
    common.normals = true;
    Layout general = common;
    general.bigEndian = true;
    const std::string fast = refusal(ply(m, common));
    EXPECT_NE(fast.find(c.expected), std::string::npos) << c.what << ": " << fast;
    EXPECT_EQ(fast, refusal(ply(m, general))) << c.what;
  }
  // Cut short inside the faces: both readers name the same place.
  const std::string whole = ply(strip(10, false), Layout{});
  const std::string cut = whole.substr(0, whole.size() - 20);
  Layout be;
  be.bigEndian = true;
  const std::string wholeBe = ply(strip(10, false), be);
  const std::string fast = refusal(cut);
  EXPECT_FALSE(fast.empty());
  EXPECT_EQ(fast, refusal(wholeBe.substr(0, wholeBe.size() - 20)));
}

TEST(PlyLayouts, NonManifoldEdgesAreCountedFromTheArrays) {
  TestMesh m = strip(6, false);
  // The strip's boundary edge 2-4 has one face, (2 4 3); these give it three
  // (and edge 0-2 two).
  m.faces.push_back({2, 4, 0});
  m.faces.push_back({2, 4, 12});
  const qv::MeshFileScan scan = qv::parseMeshBytes("ply", ply(m, Layout{}));
  EXPECT_TRUE(scan.nonManifoldFromArrays);
  EXPECT_EQ(qv::countNonManifoldEdges(scan.arrays), 1u);
}

} // namespace
