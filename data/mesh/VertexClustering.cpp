// SPDX-License-Identifier: BSD-3-Clause
#include "mesh/VertexClustering.h"

#include "mesh/TwoHalves.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace qv {
namespace {

// A cell's number in the grid, row by row; cells outside are clamped to it.
std::uint64_t cellOf(const float* p, const ClusterGrid& g) {
  std::uint64_t key = 0;
  for (int a = 2; a >= 0; --a) {
    const auto i = static_cast<std::size_t>(a);
    const double t = (static_cast<double>(p[i]) - g.origin[i]) / g.cell[i];
    const auto c = static_cast<std::int64_t>(std::floor(std::isfinite(t) ? t : 0.0));
    const std::int64_t clamped = std::clamp<std::int64_t>(c, 0, g.divisions[i] - 1);
    key = key * static_cast<std::uint64_t>(g.divisions[i]) + static_cast<std::uint64_t>(clamped);
  }
  return key;
}

struct TripleHash {
  std::size_t operator()(const std::array<std::uint32_t, 3>& t) const {
    std::uint64_t h =
        t[0] * 0x9e3779b97f4a7c15ull ^ t[1] * 0xc2b2ae3d27d4eb4full ^ t[2] * 0x165667b19e3779f9ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

// Whether face [begin, end) has 3 corners or more, all in [0, nv).
template <typename Id>
bool cornersInside(const Id* connectivity, std::size_t begin, std::size_t end, std::size_t nv) {
  if (end < begin + 3) {
    return false;
  }
  for (std::size_t i = begin; i < end; ++i) {
    if (connectivity[i] < 0 || static_cast<std::size_t>(connectivity[i]) >= nv) {
      return false;
    }
  }
  return true;
}

} // namespace

double triangleArea(const double a[3], const double b[3], const double c[3]) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2],
               z = u[0] * v[1] - u[1] * v[0];
  return 0.5 * std::sqrt(x * x + y * y + z * z);
}

template <typename Id>
double surfaceArea(const float* points, std::size_t nv, const Id* offsets, const Id* connectivity,
                   std::size_t faceCount) {
  double area = 0.0;
  for (std::size_t f = 0; f < faceCount; ++f) {
    const auto begin = static_cast<std::size_t>(offsets[f]);
    const auto end = static_cast<std::size_t>(offsets[f + 1]);
    if (!cornersInside(connectivity, begin, end, nv)) {
      continue;
    }
    auto at = [&](std::size_t i, double p[3]) {
      const float* q = points + 3 * static_cast<std::size_t>(connectivity[i]);
      p[0] = q[0];
      p[1] = q[1];
      p[2] = q[2];
    };
    double a[3], b[3], c[3];
    at(begin, a);
    for (std::size_t i = begin + 1; i + 1 < end; ++i) {
      at(i, b);
      at(i + 1, c);
      area += triangleArea(a, b, c);
    }
  }
  return area;
}

template <typename Id>
ClusteredMesh clusterVertices(const float* points, std::size_t nv, const Id* offsets,
                              const Id* connectivity, std::size_t faceCount,
                              const ClusterGrid& grid) {
  // Pass 1, both halves at once: every vertex's cell.
  std::vector<std::uint64_t> cellOfVertex(nv);
  auto cells = [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v) {
      cellOfVertex[v] = cellOf(points + 3 * v, grid);
    }
  };
  runBothHalves([&] { cells(0, nv / 2); }, [&] { cells(nv / 2, nv); });
  // Pass 2: clusters numbered in order of first appearance, their means.
  ClusteredMesh out;
  std::vector<std::uint32_t> clusterOfVertex(nv);
  std::unordered_map<std::uint64_t, std::uint32_t> clusterOfCell;
  std::vector<double> sums;
  std::vector<std::uint32_t> counts;
  std::uint64_t lastCell = 0;
  std::uint32_t lastCluster = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    // Neighbouring vertices are mostly neighbours in the file too: the last
    // cell spares most lookups.
    std::uint32_t k = lastCluster;
    if (v == 0 || cellOfVertex[v] != lastCell) {
      const auto [it, added] =
          clusterOfCell.try_emplace(cellOfVertex[v], static_cast<std::uint32_t>(counts.size()));
      if (added) {
        sums.insert(sums.end(), 3, 0.0);
        counts.push_back(0);
      }
      k = it->second;
      lastCell = cellOfVertex[v];
      lastCluster = k;
    }
    clusterOfVertex[v] = k;
    for (std::size_t a = 0; a < 3; ++a) {
      sums[3 * k + a] += static_cast<double>(points[3 * v + a]);
    }
    ++counts[k];
  }
  std::vector<std::uint64_t>().swap(cellOfVertex);
  out.points.resize(sums.size());
  for (std::size_t k = 0; k < counts.size(); ++k) {
    for (std::size_t a = 0; a < 3; ++a) {
      out.points[3 * k + a] = static_cast<float>(sums[3 * k + a] / counts[k]);
    }
  }
  // Pass 3: triangles spanning three clusters, each once (a triple is keyed
  // by its sorted corners), facing the way the input face they came from
  // faces. Snapping corners to cluster means can fold a small triangle over:
  // in the input's winding it would face inward, and two-sided lighting
  // drew it as a black speck on the proxy. Such a triangle is turned, and
  // one the snapping made flat (no direction of its own) is left out.
  std::unordered_set<std::array<std::uint32_t, 3>, TripleHash> seen;
  const auto normalOf = [](const float* p, const float* q, const float* r, double n[3]) {
    const double u[3] = {q[0] - double(p[0]), q[1] - double(p[1]), q[2] - double(p[2])};
    const double w[3] = {r[0] - double(p[0]), r[1] - double(p[1]), r[2] - double(p[2])};
    n[0] = u[1] * w[2] - u[2] * w[1];
    n[1] = u[2] * w[0] - u[0] * w[2];
    n[2] = u[0] * w[1] - u[1] * w[0];
  };
  for (std::size_t f = 0; f < faceCount; ++f) {
    const auto begin = static_cast<std::size_t>(offsets[f]);
    const auto end = static_cast<std::size_t>(offsets[f + 1]);
    if (!cornersInside(connectivity, begin, end, nv)) {
      continue;
    }
    const std::uint32_t a = clusterOfVertex[static_cast<std::size_t>(connectivity[begin])];
    for (std::size_t i = begin + 1; i + 1 < end; ++i) {
      const std::uint32_t b = clusterOfVertex[static_cast<std::size_t>(connectivity[i])];
      const std::uint32_t c = clusterOfVertex[static_cast<std::size_t>(connectivity[i + 1])];
      if (a == b || b == c || a == c) {
        continue;
      }
      double proxy[3], source[3];
      normalOf(&out.points[3 * a], &out.points[3 * b], &out.points[3 * c], proxy);
      if (!(proxy[0] * proxy[0] + proxy[1] * proxy[1] + proxy[2] * proxy[2] > 0.0)) {
        continue; // flat after snapping
      }
      std::array<std::uint32_t, 3> key = {a, b, c};
      std::sort(key.begin(), key.end());
      if (!seen.insert(key).second) {
        continue;
      }
      normalOf(points + 3 * static_cast<std::size_t>(connectivity[begin]),
               points + 3 * static_cast<std::size_t>(connectivity[i]),
               points + 3 * static_cast<std::size_t>(connectivity[i + 1]), source);
      const double facing = proxy[0] * source[0] + proxy[1] * source[1] + proxy[2] * source[2];
      if (facing < 0.0) {
        out.triangles.insert(out.triangles.end(), {a, c, b}); // folded over: turned back
      } else {
        out.triangles.insert(out.triangles.end(), {a, b, c});
      }
      out.sourceFace.push_back(f);
    }
  }
  return out;
}

// VTK's 64-bit ids are long long, a type of their own beside int64_t's long.
#define QV_CLUSTERING_FOR(Id)                                                                      \
  template ClusteredMesh clusterVertices<Id>(const float*, std::size_t, const Id*, const Id*,      \
                                             std::size_t, const ClusterGrid&);                     \
  template double surfaceArea<Id>(const float*, std::size_t, const Id*, const Id*, std::size_t);
QV_CLUSTERING_FOR(std::int32_t)
QV_CLUSTERING_FOR(std::int64_t)
QV_CLUSTERING_FOR(long long)
#undef QV_CLUSTERING_FOR

} // namespace qv
