// SPDX-License-Identifier: BSD-3-Clause
#include "MeshFiles.h"

#include "TestShapes.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"

#include <atomic>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace qvtest {

std::vector<std::vector<int>> faceVertexLists(const qv::PolyMesh& mesh) {
  std::vector<std::vector<int>> faces;
  for (const auto fh : mesh.faces()) {
    faces.emplace_back();
    for (const auto vh : mesh.fv_range(fh)) {
      faces.back().push_back(vh.idx());
    }
  }
  return faces;
}

std::string loadError(const std::string& path) {
  try {
    qv::loadMesh(path);
  } catch (const qv::MeshLoadError& e) {
    return e.what();
  }
  return "(loaded)";
}
namespace fs = std::filesystem;

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() /
          ("quatview-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, const std::string& bytes) const {
  const fs::path p = path_ / name;
  std::ofstream out(p, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    throw std::runtime_error("cannot write " + p.string());
  }
  return p.string();
}

Bytes& Bytes::text(const std::string& s) {
  s_ += s;
  return *this;
}

Bytes& Bytes::raw(std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) {
    const int shift = 8 * (big_ ? (n - 1 - i) : i);
    s_ += static_cast<char>((v >> shift) & 0xffu);
  }
  return *this;
}

Bytes& Bytes::u8(std::uint8_t v) {
  return raw(v, 1);
}
Bytes& Bytes::u16(std::uint16_t v) {
  return raw(v, 2);
}
Bytes& Bytes::u32(std::uint32_t v) {
  return raw(v, 4);
}

Bytes& Bytes::f32(float v) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &v, 4);
  return raw(bits, 4);
}

Bytes& Bytes::f64(double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, 8);
  return raw(bits, 8);
}

std::string binaryStl(const std::vector<Triangle>& triangles, const std::string& header) {
  std::string h = header.substr(0, 80);
  h.resize(80, ' ');
  Bytes b;
  b.text(h).u32(static_cast<std::uint32_t>(triangles.size()));
  for (const Triangle& t : triangles) {
    b.f32(0).f32(0).f32(0);
    for (float f : t) {
      b.f32(f);
    }
    b.u16(0);
  }
  return b.str();
}

std::string asciiStl(const std::vector<Triangle>& triangles) {
  std::string s = "solid test\n";
  for (const Triangle& t : triangles) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (int c = 0; c < 3; ++c) {
      s += "      vertex " + std::to_string(t[3 * c]) + " " + std::to_string(t[3 * c + 1]) + " " +
           std::to_string(t[3 * c + 2]) + "\n";
    }
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid test\n";
}

std::vector<Triangle> cubeTriangles() {
  // Corners as in makeCube: index bits are x, y, z.
  auto p = [](int i) {
    return std::array<float, 3>{float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)};
  };
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<Triangle> out;
  for (const auto& q : quads) {
    for (int t = 0; t < 2; ++t) {
      const int ids[3] = {q[0], q[1 + t], q[2 + t]};
      Triangle tri{};
      for (int c = 0; c < 3; ++c) {
        const auto v = p(ids[c]);
        tri[3 * c] = v[0];
        tri[3 * c + 1] = v[1];
        tri[3 * c + 2] = v[2];
      }
      out.push_back(tri);
    }
  }
  return out;
}

std::string binaryPlyTetrahedron(bool bigEndian) {
  Bytes b(bigEndian);
  b.text(std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
         " 1.0\ncomment written by hand\nelement vertex 4\nproperty float x\nproperty float y\n"
         "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
         "element face 4\nproperty list uchar int vertex_indices\ncomment last line\nend_header\n");
  const float pts[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int i = 0; i < 4; ++i) {
    b.f32(pts[i][0]).f32(pts[i][1]).f32(pts[i][2]);
    b.u8(static_cast<std::uint8_t>(60 * i)).u8(128).u8(255);
  }
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& f : faces) {
    b.u8(3).i32(f[0]).i32(f[1]).i32(f[2]);
  }
  return b.str();
}

OmQuad omQuad() {
  OmQuad q;
  // As OpenMesh 9.0 writes the quad 0 1 3 2 (see OMWriter): next, to, face.
  q.halfedges = {{2, 1, 0}, {7, 0, -1}, {4, 3, 0}, {1, 1, -1},
                 {6, 2, 0}, {3, 3, -1}, {0, 0, 0}, {5, 2, -1}};
  q.vertexHalfedges = {7, 1, 5, 3};
  q.faceHalfedges = {6};
  return q;
}

std::string omFile(const OmQuad& q) {
  Bytes b;
  b.text("OMP").u8(q.version).u32(q.vertices).u32(q.faces).u32(q.edges);
  Bytes topology;
  topology.u16(0x16f8); // halfedge topology, 8-bit signed integers
  for (const auto& h : q.halfedges) {
    for (int v : h) {
      topology.u8(static_cast<std::uint8_t>(static_cast<std::int8_t>(v)));
    }
  }
  Bytes positions;
  positions.u16(0x1600); // vertex positions, 3D float
  const float pts[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  for (std::uint32_t i = 0; i < q.vertices && i < 4; ++i) {
    positions.f32(pts[i][0]).f32(pts[i][1]).f32(pts[i][2]);
  }
  Bytes vertexTopology;
  vertexTopology.u16(0x06e0);
  for (int h : q.vertexHalfedges) {
    vertexTopology.u8(static_cast<std::uint8_t>(static_cast<std::int8_t>(h)));
  }
  if (q.topologyBeforePositions) {
    b.text(vertexTopology.str()).text(positions.str());
  } else {
    b.text(positions.str());
    if (q.extraChunk != 0) {
      b.u16(q.extraChunk).u32(0);
    }
    b.text(topology.str()).text(vertexTopology.str());
  }
  b.u16(0x06e8); // face topology
  for (int h : q.faceHalfedges) {
    b.u8(static_cast<std::uint8_t>(static_cast<std::int8_t>(h)));
  }
  b.u16(0x001c); // sentinel
  return b.str();
}

const char* const kCubeObj = "# unit cube\n"
                             "mtllib missing.mtl\n"
                             "o cube\n"
                             "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                             "v 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
                             "usemtl none\n"
                             "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\n"
                             "f 3 7 8 4\nf 1 5 7 3\nf -7 -5 -1 -3\n";

const char* const kCubeOff = "OFF\n"
                             "# a comment after the header\n"
                             "8 6 12\n"
                             "0 0 0\n1 0 0\n0 1 0\n1 1 0\n"
                             "0 0 1\n1 0 1  # a comment after a vertex\n0 1 1\n1 1 1\n"
                             "\n"
                             "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n"
                             "4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";

const char* const kCubePly = "ply\nformat ascii 1.0\ncomment cube\n"
                             "element vertex 8\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 6\n"
                             "property list uchar int vertex_indices\nend_header\n"
                             "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
                             "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n"
                             "4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";

const char* const kBowtieOff = "OFF\n5 2 0\n"
                               "0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n"
                               "3 0 1 2\n3 0 3 4\n";

const char* const kFinOff = "OFF\n5 3 0\n"
                            "0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0\n0.5 0 1\n"
                            "3 0 1 2\n3 1 0 3\n3 0 1 4\n";

} // namespace qvtest
