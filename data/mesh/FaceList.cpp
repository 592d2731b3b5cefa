#include "mesh/FaceList.h"

#include <algorithm>

namespace qv {

bool FaceList::add(std::vector<std::uint32_t>& face, Repeats repeats) {
  ++faces_;
  // Sorting a copy finds repeats in O(n log n): a single face may list
  // millions of indices in a hostile file.
  scratch_.assign(face.begin(), face.end());
  std::sort(scratch_.begin(), scratch_.end());
  const bool hasRepeats = std::adjacent_find(scratch_.begin(), scratch_.end()) != scratch_.end();
  if (hasRepeats) {
    if (repeats == Repeats::Drop) {
      ++degenerate_;
      return false;
    }
    // Keep the first occurrence of each vertex, in order, as OpenMesh does.
    std::vector<std::uint32_t> kept;
    kept.reserve(face.size());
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
    const std::uint64_t a = face[i];
    const std::uint64_t b = face[(i + 1) % face.size()];
    edges_.push_back(a < b ? (a << 32) | b : (b << 32) | a);
  }
  return true;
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
