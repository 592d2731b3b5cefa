// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Helpers for the mesh tests: a scratch directory, and byte builders to write
// binary PLY/STL/OM files by hand, byte by byte.
#include "mesh/Mesh.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace qvtest {

// A fresh directory under the system temp dir, removed with its content.
class TempDir {
public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  // Writes bytes to <dir>/<name>; returns the full path.
  std::string write(const std::string& name, const std::string& bytes) const;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

private:
  std::filesystem::path path_;
};

// The message loading `path` fails with ("(loaded)" when it loads).
std::string loadError(const std::string& path);

// Each face's vertex ids in the order OpenMesh circulates them: two meshes
// with equal lists have the same faces, in order, on the same vertices.
std::vector<std::vector<int>> faceVertexLists(const qv::PolyMesh& mesh);

// Appends little- or big-endian binary values.
class Bytes {
public:
  explicit Bytes(bool bigEndian = false) : big_(bigEndian) {}
  Bytes& text(const std::string& s);
  Bytes& u8(std::uint8_t v);
  Bytes& u16(std::uint16_t v);
  Bytes& u32(std::uint32_t v);
  Bytes& i32(std::int32_t v) { return u32(static_cast<std::uint32_t>(v)); }
  Bytes& f32(float v);
  Bytes& f64(double v);
  Bytes& raw(std::uint64_t v, int n);
  const std::string& str() const { return s_; }

private:
  bool big_;
  std::string s_;
};

using Triangle = std::array<float, 9>;

// A binary STL of the triangles (normals zero), with an optional 80-byte header text.
std::string binaryStl(const std::vector<Triangle>& triangles, const std::string& header = "");
// The same triangles as ASCII STL.
std::string asciiStl(const std::vector<Triangle>& triangles);
// The unit cube as 12 triangles.
std::vector<Triangle> cubeTriangles();

// A tetrahedron (4 vertices, 4 triangles) as binary PLY in the given byte order.
std::string binaryPlyTetrahedron(bool bigEndian);

// A unit quad as an OpenMesh .om 2.2 file, laid out field by field as
// OpenMesh 9.0 writes it, so tests can break one field at a time.
struct OmQuad {
  std::uint8_t version = (2 << 5) | 2;
  std::uint32_t vertices = 4, faces = 1, edges = 4;
  std::vector<std::array<int, 3>> halfedges; // next, to-vertex, face; 2 per edge
  std::vector<int> vertexHalfedges;          // one outgoing halfedge per vertex
  std::vector<int> faceHalfedges;
  bool topologyBeforePositions = false;
  std::uint16_t extraChunk = 0; // a chunk header to insert after the positions (0: none)
};
OmQuad omQuad();
std::string omFile(const OmQuad& q);

// Small text meshes with known answers.
extern const char* const kCubeObj;   // unit cube, 8 vertices, 6 quads
extern const char* const kCubeOff;   // the same with a comment after the header
extern const char* const kCubePly;   // ASCII PLY of the same cube
extern const char* const kBowtieOff; // two triangles sharing one vertex
extern const char* const kFinOff;    // three triangles sharing one edge

} // namespace qvtest
