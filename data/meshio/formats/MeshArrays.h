// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A mesh as flat arrays, the way a format reader parses it once: what the
// direct triangle build, and the canonical copy for OpenMesh's reader when
// that build does not apply, are both made from.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace qv {

struct MeshArrays {
  std::vector<float> points;         // x y z per vertex, in file order
  std::vector<float> normals;        // nx ny nz per vertex, or empty
  std::vector<unsigned char> colors; // r g b per vertex, or empty
  // Every face as the file lists it (repeated corners included), corners
  // back to back. faceOffsets stays empty while every face is a triangle
  // (the common case costs nothing); at the first other face it is filled
  // in: face f is faceIndices[faceOffsets[f] .. faceOffsets[f + 1]).
  std::vector<std::uint32_t> faceIndices;
  std::vector<std::size_t> faceOffsets;

  std::size_t vertexCount() const { return points.size() / 3; }
  bool allTriangles() const { return faceOffsets.empty(); }
  std::size_t faceCount() const {
    return faceOffsets.empty() ? faceIndices.size() / 3 : faceOffsets.size() - 1;
  }
  std::size_t faceSize(std::size_t f) const {
    return faceOffsets.empty() ? 3 : faceOffsets[f + 1] - faceOffsets[f];
  }
  const std::uint32_t* face(std::size_t f) const {
    return faceIndices.data() + (faceOffsets.empty() ? 3 * f : faceOffsets[f]);
  }

  // Appends one face.
  void addFace(const std::uint32_t* corners, std::size_t n) {
    if (faceOffsets.empty() && n != 3) {
      const std::size_t triangles = faceIndices.size() / 3;
      faceOffsets.reserve(triangles + 2);
      for (std::size_t f = 0; f <= triangles; ++f) {
        faceOffsets.push_back(3 * f);
      }
    }
    faceIndices.insert(faceIndices.end(), corners, corners + n);
    if (!faceOffsets.empty()) {
      faceOffsets.push_back(faceIndices.size());
    }
  }
};

} // namespace qv
