#include "meshio/formats/ArrayFaceCounts.h"

#include "mesh/FaceList.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace qv {
namespace {

// Whether a face lists some vertex twice. Small faces compare pairs; a big
// one (a hostile file may list millions of corners in one face) sorts a copy.
bool hasRepeats(const std::uint32_t* c, std::size_t n, std::vector<std::uint32_t>& scratch) {
  if (n == 3) {
    return c[0] == c[1] || c[1] == c[2] || c[0] == c[2];
  }
  if (n <= 16) {
    for (std::size_t i = 1; i < n; ++i) {
      if (std::find(c, c + i, c[i]) != c + i) {
        return true;
      }
    }
    return false;
  }
  scratch.assign(c, c + n);
  std::sort(scratch.begin(), scratch.end());
  return std::adjacent_find(scratch.begin(), scratch.end()) != scratch.end();
}

} // namespace

void countArrayFaces(MeshFileScan& scan, std::size_t shortFaces) {
  const MeshArrays& a = scan.arrays;
  const std::size_t nf = a.faceCount();
  std::vector<bool> used(scan.vertices, false);
  std::vector<std::uint32_t> scratch;
  std::size_t degenerate = shortFaces;
  for (std::size_t f = 0; f < nf; ++f) {
    const std::uint32_t* c = a.face(f);
    const std::size_t n = a.faceSize(f);
    if (hasRepeats(c, n, scratch)) {
      ++degenerate;
      continue;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (c[i] < used.size()) { // (validated already; never trusted for an index)
        used[c[i]] = true;
      }
    }
  }
  scan.faces = nf + shortFaces;
  scan.degenerateFaces = degenerate;
  scan.unreferencedVertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), false));
  scan.nonManifoldFromArrays = true;
}

std::size_t countNonManifoldEdges(const MeshArrays& a) {
  const std::size_t nf = a.faceCount();
  std::vector<std::uint64_t> edges;
  edges.reserve(a.faceIndices.size());
  std::vector<std::uint32_t> scratch;
  for (std::size_t f = 0; f < nf; ++f) {
    const std::uint32_t* c = a.face(f);
    const std::size_t n = a.faceSize(f);
    if (hasRepeats(c, n, scratch)) {
      continue;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t u = c[i];
      const std::uint64_t v = c[(i + 1) % n];
      edges.push_back(u < v ? (u << 32) | v : (v << 32) | u);
    }
  }
  return countEdgesOfMoreThanTwoFaces(std::move(edges));
}

} // namespace qv
