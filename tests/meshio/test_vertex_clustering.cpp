// SPDX-License-Identifier: BSD-3-Clause
// clusterVertices (mesh/VertexClustering.h), the level-of-detail proxy's
// simplification: one point per occupied cell at its vertices' mean, each
// triangle over three cells once, in the input's winding.
#include "mesh/VertexClustering.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <set>
#include <vector>

namespace {

struct Grid {
  std::vector<float> points;
  std::vector<std::int32_t> offsets{0};
  std::vector<std::int32_t> connectivity;
};

// An n x n vertex grid on z = 0 in [0, 1]^2, two counter-clockwise triangles a
// square (normals +z), or one quad a square.
Grid plane(int n, bool quads = false) {
  Grid g;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      g.points.insert(g.points.end(), {float(i) / float(n - 1), float(j) / float(n - 1), 0.0f});
    }
  }
  auto face = [&](std::initializer_list<std::int32_t> c) {
    g.connectivity.insert(g.connectivity.end(), c);
    g.offsets.push_back(static_cast<std::int32_t>(g.connectivity.size()));
  };
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const std::int32_t a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      if (quads) {
        face({a, b, c, d});
      } else {
        face({a, b, c});
        face({a, c, d});
      }
    }
  }
  return g;
}

qv::ClusteredMesh cluster(const Grid& g, int cells) {
  qv::ClusterGrid grid;
  grid.origin = {0, 0, 0};
  grid.cell = {1.0001 / cells, 1.0001 / cells, 1.0};
  grid.divisions = {cells, cells, 1};
  return qv::clusterVertices(g.points.data(), g.points.size() / 3, g.offsets.data(),
                             g.connectivity.data(), g.offsets.size() - 1, grid);
}

double signedArea(const qv::ClusteredMesh& m, std::size_t t) {
  const float* a = m.points.data() + 3 * m.triangles[3 * t];
  const float* b = m.points.data() + 3 * m.triangles[3 * t + 1];
  const float* c = m.points.data() + 3 * m.triangles[3 * t + 2];
  return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

TEST(VertexClustering, APlaneBecomesTheCellsGridInItsWinding) {
  const Grid g = plane(61);
  const qv::ClusteredMesh m = cluster(g, 10);
  EXPECT_EQ(m.points.size() / 3, 100u); // every cell holds vertices
  const std::size_t nt = m.triangles.size() / 3;
  ASSERT_GT(nt, 100u);
  EXPECT_LT(nt, 400u);
  std::set<std::array<std::uint32_t, 3>> seen;
  double area = 0.0;
  for (std::size_t t = 0; t < nt; ++t) {
    std::array<std::uint32_t, 3> k = {m.triangles[3 * t], m.triangles[3 * t + 1],
                                      m.triangles[3 * t + 2]};
    EXPECT_TRUE(k[0] != k[1] && k[1] != k[2] && k[0] != k[2]);
    std::sort(k.begin(), k.end());
    EXPECT_TRUE(seen.insert(k).second) << "triangle " << t << " twice";
    EXPECT_GT(signedArea(m, t), 0.0) << "triangle " << t << " turned over";
    area += signedArea(m, t);
  }
  // The cluster means span [0.05, 0.95]^2 (cell centres): the proxy covers it
  // once, without overlaps.
  EXPECT_NEAR(area, 0.9 * 0.9, 0.02);
}

TEST(VertexClustering, AClustersPointIsTheMeanOfItsVertices) {
  Grid g;
  g.points = {0.1f, 0.1f, 0, 0.3f, 0.2f, 0, 0.2f, 0.4f, 0.5f, // cell (0, 0)
              0.9f, 0.1f, 0, 0.1f, 0.9f, 0};
  g.connectivity = {0, 3, 4, 1, 3, 4, 2, 3, 4};
  g.offsets = {0, 3, 6, 9};
  const qv::ClusteredMesh m = cluster(g, 2);
  ASSERT_EQ(m.points.size(), 9u);
  EXPECT_NEAR(m.points[0], 0.2f, 1e-6);
  EXPECT_NEAR(m.points[1], 0.7f / 3, 1e-6);
  EXPECT_NEAR(m.points[2], 0.5f / 3, 1e-6);
  // Three faces, one cell triple: one triangle, from the first of them.
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.sourceFace, std::vector<std::size_t>{0});
}

TEST(VertexClustering, QuadsAreFannedAndEachTriangleNamesItsFace) {
  const Grid g = plane(31, true);
  const qv::ClusteredMesh m = cluster(g, 6);
  ASSERT_FALSE(m.triangles.empty());
  for (std::size_t t = 0; t < m.sourceFace.size(); ++t) {
    EXPECT_GT(signedArea(m, t), 0.0);
    const std::size_t f = m.sourceFace[t];
    ASSERT_LT(f, g.offsets.size() - 1);
    // The face's corners fall into the triangle's three cells (and one more
    // at most: a quad's fourth corner).
    const std::set<std::uint32_t> tri(m.triangles.begin() + 3 * t, m.triangles.begin() + 3 * t + 3);
    std::size_t inside = 0;
    for (std::int32_t i = g.offsets[f]; i < g.offsets[f + 1]; ++i) {
      const float* p = g.points.data() + 3 * g.connectivity[static_cast<std::size_t>(i)];
      for (const std::uint32_t k : tri) {
        const float* q = m.points.data() + 3 * k;
        inside += std::fabs(p[0] - q[0]) < 1.0 / 6 && std::fabs(p[1] - q[1]) < 1.0 / 6 ? 1 : 0;
      }
    }
    EXPECT_GE(inside, 3u) << "triangle " << t << " is not near face " << f;
  }
}

TEST(VertexClustering, FacesWithCornersOutsideThePointsAreSkipped) {
  Grid g = plane(11);
  g.connectivity[4] = 9999;                   // face 1's second corner
  g.connectivity[6] = -1;                     // face 2's first
  const qv::ClusteredMesh m = cluster(g, 10); // a cell per square: every face spans three
  for (const std::size_t f : m.sourceFace) {
    EXPECT_NE(f, 1u);
    EXPECT_NE(f, 2u);
  }
  EXPECT_FALSE(m.sourceFace.empty());
}

} // namespace

// Issue 27, item 23: snapping corners to cluster means folded some small
// triangles over; in the input's winding they faced inward and two-sided
// lighting drew them as black specks on the proxy of a bumpy surface.
TEST(VertexClustering, EveryTriangleFacesTheWayItsSourceFaceFaces) {
  // A wavy, jittered sphere of triangles (outward winding), clustered coarsely.
  Grid g;
  g.offsets = {0};
  const int slices = 120, stacks = 60;
  std::uint32_t seed = 12345;
  auto jitter = [&seed] {
    seed = seed * 1664525u + 1013904223u;
    return (static_cast<double>(seed >> 8) / 16777216.0 - 0.5) * 0.03;
  };
  for (int j = 0; j <= stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const double th = M_PI * j / stacks, ph = 2 * M_PI * i / slices;
      const double r = 1.0 + 0.08 * std::sin(7 * ph) * std::sin(5 * th) + jitter();
      g.points.insert(g.points.end(),
                      {float(r * std::sin(th) * std::cos(ph)),
                       float(r * std::sin(th) * std::sin(ph)), float(r * std::cos(th))});
    }
  }
  auto id = [&](int i, int j) {
    return static_cast<std::int32_t>(j * slices + (i % slices));
  };
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      for (const auto& f :
           {std::array<std::int32_t, 3>{id(i, j), id(i, j + 1), id(i + 1, j + 1)},
            std::array<std::int32_t, 3>{id(i, j), id(i + 1, j + 1), id(i + 1, j)}}) {
        g.connectivity.insert(g.connectivity.end(), f.begin(), f.end());
        g.offsets.push_back(static_cast<std::int32_t>(g.connectivity.size()));
      }
    }
  }
  qv::ClusterGrid grid;
  grid.origin = {-1.2, -1.2, -1.2};
  grid.cell = {0.11, 0.11, 0.11};
  grid.divisions = {22, 22, 22};
  const qv::ClusteredMesh m =
      qv::clusterVertices(g.points.data(), g.points.size() / 3, g.offsets.data(),
                          g.connectivity.data(), g.offsets.size() - 1, grid);
  ASSERT_GT(m.sourceFace.size(), 1000u);
  auto normal = [](const float* a, const float* b, const float* c) {
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    return std::array<double, 3>{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                                 u[0] * v[1] - u[1] * v[0]};
  };
  int inward = 0, flat = 0;
  for (std::size_t t = 0; t < m.sourceFace.size(); ++t) {
    const auto n = normal(&m.points[3 * m.triangles[3 * t]], &m.points[3 * m.triangles[3 * t + 1]],
                          &m.points[3 * m.triangles[3 * t + 2]]);
    const std::int32_t* f = &g.connectivity[static_cast<std::size_t>(g.offsets[m.sourceFace[t]])];
    const auto s = normal(&g.points[3 * f[0]], &g.points[3 * f[1]], &g.points[3 * f[2]]);
    const double facing = n[0] * s[0] + n[1] * s[1] + n[2] * s[2];
    inward += facing < 0.0 ? 1 : 0;
    flat += (n[0] == 0 && n[1] == 0 && n[2] == 0) ? 1 : 0;
  }
  EXPECT_EQ(inward, 0) << "of " << m.sourceFace.size() << " proxy triangles";
  EXPECT_EQ(flat, 0);
}
