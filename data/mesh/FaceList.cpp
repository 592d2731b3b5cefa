// SPDX-License-Identifier: BSD-3-Clause
#include "mesh/FaceList.h"

#include <algorithm>

namespace qv {

bool FaceList::add(std::vector<std::uint32_t>& face, Repeats repeats) {
  ++faces_;
  if (hasRepeatedCorner(face.data(), face.size(), scratch_)) {
    if (repeats == Repeats::Drop) {
      ++degenerate_;
      return false;
    }
    // Keep the first occurrence of each vertex, in order, as OpenMesh does
    // (found in the sorted distinct vertices: O(n log n) for a big face).
    std::vector<std::uint32_t> kept;
    kept.reserve(face.size());
    scratch_.assign(face.begin(), face.end());
    std::sort(scratch_.begin(), scratch_.end());
    scratch_.erase(std::unique(scratch_.begin(), scratch_.end()), scratch_.end());
    std::vector<bool> seen(scratch_.size(), false);
    for (std::uint32_t v : face) {
      const auto at = static_cast<std::size_t>(
          std::lower_bound(scratch_.begin(), scratch_.end(), v) - scratch_.begin());
      if (!seen[at]) {
        seen[at] = true;
        kept.push_back(v);
      }
    }
    face.swap(kept);
  }
  if (face.size() < 3) {
    ++degenerate_;
    return false;
  }
  for (std::size_t i = 0; i < face.size(); ++i) {
    edges_.push_back(edgeKey(face[i], face[(i + 1) % face.size()]));
  }
  return true;
}

bool hasRepeatedCorner(const std::uint32_t* c, std::size_t n, std::vector<std::uint32_t>& scratch) {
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

std::size_t FaceList::unreferenced(std::size_t vertexCount) const {
  std::vector<bool> used(vertexCount, false);
  for (std::uint64_t e : edges_) {
    const std::uint64_t a = e >> 32, b = e & 0xffffffffu;
    if (a < vertexCount) {
      used[a] = true;
    }
    if (b < vertexCount) {
      used[b] = true;
    }
  }
  return static_cast<std::size_t>(std::count(used.begin(), used.end(), false));
}

std::size_t FaceList::nonManifoldEdges() const {
  return countEdgesOfMoreThanTwoFaces(edges_);
}

std::size_t countEdgesOfMoreThanTwoFaces(std::vector<std::uint64_t> edges) {
  std::sort(edges.begin(), edges.end());
  std::size_t count = 0;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) {
      ++j;
    }
    if (j - i > 2) {
      ++count;
    }
    i = j;
  }
  return count;
}

} // namespace qv
