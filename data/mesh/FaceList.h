// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The faces of a file as its parser saw them, kept only as edges: enough to
// count edges shared by more than two faces, which OpenMesh cannot represent
// (it re-adds such faces on duplicated vertices, so after loading they are gone).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace qv {

class FaceList {
public:
  // How a reader treats a face that lists a vertex twice.
  enum class Repeats {
    Drop,   // OpenMesh's importer rejects the face (OFF, PLY, STL)
    Remove, // OpenMesh's OBJ reader removes the repeats first
  };

  // Adds a face; returns false when it is degenerate (fewer than 3 distinct
  // vertices), i.e. the reader will drop it. `face` may be reordered.
  bool add(std::vector<std::uint32_t>& face, Repeats repeats);

  std::size_t faces() const { return faces_; }
  std::size_t degenerate() const { return degenerate_; }
  // Edges (unordered vertex pairs) used by more than two faces.
  std::size_t nonManifoldEdges() const;
  // Vertices 0..vertexCount-1 that no kept face uses.
  std::size_t unreferenced(std::size_t vertexCount) const;

private:
  std::vector<std::uint64_t> edges_;
  std::vector<std::uint32_t> scratch_;
  std::size_t faces_ = 0;
  std::size_t degenerate_ = 0;
};

// Whether a face lists some vertex twice (what a reader that drops such
// faces checks). `scratch` is reused memory: a big face, and a hostile file
// may list millions of corners in one, is checked by sorting a copy.
bool hasRepeatedCorner(const std::uint32_t* corners, std::size_t n,
                       std::vector<std::uint32_t>& scratch);

// The key of the edge between two vertices, either way round.
inline std::uint64_t edgeKey(std::uint64_t a, std::uint64_t b) {
  return a < b ? (a << 32) | b : (b << 32) | a;
}

// Of these edge keys (edgeKey), how many distinct ones occur more than twice
// (sorts them).
std::size_t countEdgesOfMoreThanTwoFaces(std::vector<std::uint64_t> edges);

} // namespace qv
