// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/ArrayFaceCounts.h"

#include "mesh/FaceList.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace qv {

void countArrayFaces(MeshFileScan& scan, std::size_t shortFaces) {
  const MeshArrays& a = scan.arrays;
  const std::size_t nf = a.faceCount();
  std::vector<bool> used(scan.vertices, false);
  std::vector<std::uint32_t> scratch;
  std::size_t degenerate = shortFaces;
  for (std::size_t f = 0; f < nf; ++f) {
    const std::uint32_t* c = a.face(f);
    const std::size_t n = a.faceSize(f);
    if (hasRepeatedCorner(c, n, scratch)) {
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
    if (hasRepeatedCorner(c, n, scratch)) {
      continue;
    }
    for (std::size_t i = 0; i < n; ++i) {
      edges.push_back(edgeKey(c[i], c[(i + 1) % n]));
    }
  }
  return countEdgesOfMoreThanTwoFaces(std::move(edges));
}

} // namespace qv
