// SPDX-License-Identifier: BSD-3-Clause
#include "mesh/TriangleMeshBuilder.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <vector>

namespace qv {
namespace {
using VH = PolyMesh::VertexHandle;
using HH = PolyMesh::HalfedgeHandle;
using FH = PolyMesh::FaceHandle;
constexpr std::uint32_t kNone = 0xffffffffu;

// Corner d = 3f + k runs tris[d] -> tris[nextCorner(d)].
std::size_t nextCorner(std::size_t d) {
  return d - d % 3 + (d % 3 + 1) % 3;
}

bool fail(PolyMesh& mesh) {
  mesh.clear();
  return false;
}
} // namespace

bool buildTriangleMesh(const float* points, std::size_t nv, const std::uint32_t* tri,
                       std::size_t nf, PolyMesh& mesh) {
  const std::size_t nd = 3 * nf;
  if (nv >= std::numeric_limits<int>::max() / 2 || nd >= std::numeric_limits<int>::max() / 2) {
    return fail(mesh);
  }
  for (std::size_t d = 0; d < nd; ++d) {
    if (tri[d] >= nv || tri[d] == tri[nextCorner(d)]) {
      return fail(mesh);
    }
  }
  // The directed edges bucketed by their smaller vertex (a counting sort).
  std::vector<std::uint32_t> start(nv + 1, 0);
  for (std::size_t d = 0; d < nd; ++d) {
    ++start[std::min(tri[d], tri[nextCorner(d)]) + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) {
    start[v + 1] += start[v];
  }
  std::vector<std::uint32_t> bucket(nd);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t d = 0; d < nd; ++d) {
      bucket[fill[std::min(tri[d], tri[nextCorner(d)])]++] = static_cast<std::uint32_t>(d);
    }
  }
  // Pairs: one halfedge per corner; a corner without a partner gets a
  // boundary twin. Halfedges 2e and 2e + 1 are edge e's, as OpenMesh stores.
  std::vector<std::uint32_t> half(nd, kNone);
  std::size_t edges = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
      const std::uint32_t d = bucket[i];
      if (half[d] != kNone) {
        continue;
      }
      const std::uint32_t hi = std::max(tri[d], tri[nextCorner(d)]);
      std::uint32_t partner = kNone;
      for (std::uint32_t j = i + 1; j < start[v + 1]; ++j) {
        const std::uint32_t e = bucket[j];
        if (std::max(tri[e], tri[nextCorner(e)]) != hi) {
          continue;
        }
        if (partner != kNone || half[e] != kNone || tri[e] == tri[d]) {
          return fail(mesh); // a third triangle on the edge, or the same direction twice
        }
        partner = e;
      }
      half[d] = static_cast<std::uint32_t>(2 * edges);
      if (partner != kNone) {
        half[partner] = static_cast<std::uint32_t>(2 * edges + 1);
      }
      ++edges;
    }
  }
  std::vector<std::uint32_t>().swap(bucket);
  std::vector<std::uint32_t>().swap(start);

  mesh.clear();
  mesh.resize(nv, edges, nf);
  if (nv > 0) {
    std::memcpy(mesh.property(mesh.points_pph()).data_vector()[0].data(), points, 12 * nv);
  }
  std::vector<char> paired(2 * edges, 0);
  for (std::size_t d = 0; d < nd; ++d) {
    const HH h(static_cast<int>(half[d]));
    mesh.set_vertex_handle(h, VH(static_cast<int>(tri[nextCorner(d)])));
    mesh.set_face_handle(h, FH(static_cast<int>(d / 3)));
    mesh.set_next_halfedge_handle(h, HH(static_cast<int>(half[nextCorner(d)])));
    paired[half[d]] = 1;
    if (d % 3 == 2) { // as add_face leaves it
      mesh.set_halfedge_handle(FH(static_cast<int>(d / 3)), h);
    }
    mesh.set_halfedge_handle(VH(static_cast<int>(tri[d])), h); // an outgoing halfedge
  }
  // Boundary halfedges: the unpaired twin of a corner u -> v runs v -> u.
  std::vector<std::uint32_t> outBoundary(nv, kNone);
  for (std::size_t d = 0; d < nd; ++d) {
    const std::uint32_t twin = half[d] ^ 1u;
    if (paired[twin]) {
      continue;
    }
    const std::uint32_t from = tri[nextCorner(d)];
    if (outBoundary[from] != kNone) {
      return fail(mesh); // two boundary gaps at one vertex: more than one fan
    }
    outBoundary[from] = twin;
    mesh.set_vertex_handle(HH(static_cast<int>(twin)), VH(static_cast<int>(tri[d])));
  }
  for (std::size_t v = 0; v < nv; ++v) {
    if (outBoundary[v] == kNone) {
      continue;
    }
    const HH b(static_cast<int>(outBoundary[v]));
    const auto to = static_cast<std::size_t>(mesh.to_vertex_handle(b).idx());
    if (outBoundary[to] == kNone) {
      return fail(mesh);
    }
    mesh.set_next_halfedge_handle(b, HH(static_cast<int>(outBoundary[to])));
    mesh.set_halfedge_handle(VH(static_cast<int>(v)), b); // boundary vertices start there
  }
  // One fan per vertex: circulating from its halfedge meets all its corners.
  std::vector<std::uint32_t> valence(nv, 0);
  for (std::size_t d = 0; d < nd; ++d) {
    ++valence[tri[d]];
  }
  for (std::size_t v = 0; v < nv; ++v) {
    const HH h0 = mesh.halfedge_handle(VH(static_cast<int>(v)));
    if (!h0.is_valid()) {
      continue; // isolated
    }
    HH h = h0;
    std::uint32_t n = 0, steps = 0;
    do {
      n += mesh.face_handle(h).is_valid() ? 1 : 0;
      h = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h));
    } while (h != h0 && ++steps <= valence[v]);
    if (n != valence[v] || h != h0) {
      return fail(mesh);
    }
  }
  return true;
}

} // namespace qv
