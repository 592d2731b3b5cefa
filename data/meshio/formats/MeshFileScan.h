#pragma once
// What a format validator learned about a mesh file before OpenMesh reads it.
// OpenMesh 9.0's readers misbehave on malformed input (heap writes, hangs,
// silent loss), so every file is parsed and checked here first and then
// rewritten into a canonical copy in the subset each reader handles correctly.
#include "meshio/formats/MeshFormatError.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace qv {

struct MeshFileScan {
  std::string canonical;            // the normalised bytes OpenMesh reads
  std::string canonicalExtension;   // the reader that gets them: obj, off, ply, stl, om
  std::string detail;               // e.g. "binary big-endian PLY", "ASCII STL"
  std::size_t vertices = 0;         // vertex records (STL: distinct corner points)
  std::size_t faces = 0;            // face records
  std::size_t degenerateFaces = 0;  // fewer than 3 distinct vertices: readers drop them
  std::size_t nonManifoldEdges = 0; // edges used by more than two faces
  // Set instead of nonManifoldEdges where counting is costly (a sort of all
  // edges) and a manifold build makes it unnecessary: the loader calls it
  // only when the direct triangle build refuses the mesh.
  std::function<std::size_t()> countNonManifoldEdges;
  std::optional<std::size_t> unreferencedVertices; // used by no kept face (when known)
  bool normals = false;                            // the canonical copy carries per-vertex normals
  bool colors = false;                             // ... and per-vertex colours
  // Which vertices the reader fills with a normal or colour (empty: all).
  // OpenMesh's OBJ reader sets them only through face corners.
  std::vector<bool> normalFilled;
  std::vector<bool> colorFilled;
  std::vector<std::string> warnings;
  // STL only: the merged vertices (packed float triples, in id order) and
  // every triangle's three ids, as the validator numbered them. The direct
  // triangle build takes them instead of merging the copy's corners again.
  std::vector<float> stlPoints;
  std::vector<std::uint32_t> stlTriangles;
};

} // namespace qv
