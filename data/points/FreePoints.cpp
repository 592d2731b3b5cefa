// SPDX-License-Identifier: BSD-3-Clause
#include "points/FreePoints.h"

namespace qv {

std::vector<std::uint32_t> freeVertices(std::size_t nv, const FaceCorners& faces) {
  std::vector<unsigned char> used(nv, 0);
  const std::size_t corners =
      faces.offsets == nullptr ? 3 * faces.faces : (faces.faces ? faces.offsets[faces.faces] : 0);
  for (std::size_t c = 0; c < corners; ++c) {
    if (faces.corners[c] < nv) {
      used[faces.corners[c]] = 1;
    }
  }
  std::vector<std::uint32_t> out;
  for (std::size_t v = 0; v < nv; ++v) {
    if (!used[v]) {
      out.push_back(static_cast<std::uint32_t>(v));
    }
  }
  return out;
}

std::vector<std::uint32_t> dragSample(const std::vector<std::uint32_t>& points,
                                      std::size_t budget) {
  if (budget == 0 || points.size() <= budget) {
    return points;
  }
  const std::size_t step = (points.size() + budget - 1) / budget;
  std::vector<std::uint32_t> out;
  out.reserve(points.size() / step + 1);
  for (std::size_t i = 0; i < points.size(); i += step) {
    out.push_back(points[i]);
  }
  return out;
}

} // namespace qv
