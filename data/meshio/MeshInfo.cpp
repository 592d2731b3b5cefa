// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/MeshInfo.h"

#include <OpenMesh/Core/Mesh/ArrayItems.hh>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace qv {
namespace {

glm::dvec3 at(const PolyMesh& mesh, PolyMesh::VertexHandle vh) {
  const auto& p = mesh.point(vh);
  return {p[0], p[1], p[2]};
}

std::size_t countBoundaryLoops(const PolyMesh& mesh) {
  std::vector<bool> seen(mesh.n_halfedges(), false);
  std::size_t loops = 0;
  for (const auto heh : mesh.halfedges()) {
    if (!mesh.is_boundary(heh) || seen[static_cast<std::size_t>(heh.idx())]) {
      continue;
    }
    ++loops;
    auto h = heh;
    // Bounded walk: a loop can never be longer than all halfedges.
    for (std::size_t steps = 0; steps <= mesh.n_halfedges(); ++steps) {
      seen[static_cast<std::size_t>(h.idx())] = true;
      h = mesh.next_halfedge_handle(h);
      if (h == heh) {
        break;
      }
    }
  }
  return loops;
}

} // namespace

namespace {

template <typename Iterator> std::size_t propertyBytes(Iterator begin, Iterator end) {
  std::size_t bytes = 0;
  for (auto it = begin; it != end; ++it) {
    if (*it != nullptr && (*it)->size_of() != OpenMesh::BaseProperty::UnknownSize) {
      bytes += (*it)->size_of();
    }
  }
  return bytes;
}

MeshInfo::Memory memoryOf(const PolyMesh& m, const MeshInfo& info) {
  MeshInfo::Memory out;
  out.halfedgeMesh = m.n_vertices() * sizeof(OpenMesh::ArrayItems::Vertex) +
                     m.n_edges() * sizeof(OpenMesh::ArrayItems::Edge) +
                     m.n_faces() * sizeof(OpenMesh::ArrayItems::Face) +
                     propertyBytes(m.vprops_begin(), m.vprops_end()) +
                     propertyBytes(m.hprops_begin(), m.hprops_end()) +
                     propertyBytes(m.eprops_begin(), m.eprops_end()) +
                     propertyBytes(m.fprops_begin(), m.fprops_end());
  std::size_t corners = 0;
  for (const auto& [size, count] : info.faceSizes) {
    corners += size * count;
  }
  // toPolyData's layout (mesh/MeshBridge.h): float points and normals, byte
  // colours, 32-bit cell arrays while the ids fit (test_mesh_info checks it
  // against VTK's own count of the polydata).
  const std::size_t id = corners < (std::size_t{1} << 31) ? 4 : 8;
  out.drawnSurface =
      m.n_vertices() * (12 + (m.has_vertex_normals() ? 12 : 0) + (m.has_vertex_colors() ? 3 : 0)) +
      (corners + m.n_faces() + 1) * id;
  const bool polygons = info.faceSizes.size() > 1 || info.faceSizes.count(3) == 0;
  out.parsedArrays =
      info.vertices * 12 + corners * 4 + (polygons && info.faces > 0 ? (info.faces + 1) * 8 : 0);
  return out;
}

} // namespace

MeshInfo computeMeshInfo(const PolyMesh& mesh) {
  MeshInfo info;
  info.vertices = mesh.n_vertices();
  info.faces = mesh.n_faces();
  info.edges = mesh.n_edges();
  info.eulerCharacteristic = static_cast<long long>(info.vertices) -
                             static_cast<long long>(info.edges) +
                             static_cast<long long>(info.faces);

  if (info.vertices > 0) {
    glm::dvec3 lo(at(mesh, *mesh.vertices_begin())), hi(lo);
    for (const auto vh : mesh.vertices()) {
      lo = glm::min(lo, at(mesh, vh));
      hi = glm::max(hi, at(mesh, vh));
    }
    info.bounds = std::array<double, 6>{lo.x, hi.x, lo.y, hi.y, lo.z, hi.z};
    const glm::dvec3 c = 0.5 * (lo + hi);
    info.center = std::array<double, 3>{c.x, c.y, c.z};
  }

  // Area and signed volume over a fan of triangles per face.
  double signedVolume = 0.0;
  std::vector<glm::dvec3> corners;
  for (const auto fh : mesh.faces()) {
    corners.clear();
    for (const auto vh : mesh.fv_range(fh)) {
      corners.push_back(at(mesh, vh));
    }
    ++info.faceSizes[corners.size()];
    for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
      const glm::dvec3& a = corners[0];
      const glm::dvec3& b = corners[i];
      const glm::dvec3& c = corners[i + 1];
      info.area += 0.5 * glm::length(glm::cross(b - a, c - a));
      signedVolume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
  }

  for (const auto eh : mesh.edges()) {
    info.boundaryEdges += mesh.is_boundary(eh) ? 1 : 0;
  }
  info.boundaryLoops = countBoundaryLoops(mesh);
  for (const auto vh : mesh.vertices()) {
    if (mesh.is_isolated(vh)) {
      ++info.isolatedVertices;
    } else if (!mesh.is_manifold(vh)) {
      ++info.nonManifoldVertices; // more than one boundary gap: several fans
    }
  }
  info.closed = info.faces > 0 && info.boundaryEdges == 0 && info.nonManifoldVertices == 0;
  if (info.closed) {
    info.volume = std::fabs(signedVolume);
    info.signedVolume = signedVolume;
    info.facesInward = signedVolume < 0.0;
  }
  addOrientationWarning(info);
  info.memory = memoryOf(mesh, info);
  return info;
}

void addOrientationWarning(MeshInfo& info) {
  if (!info.facesInward || !info.signedVolume) {
    return;
  }
  char text[160];
  std::snprintf(text, sizeof text,
                "the faces point inward (signed volume %.6g): normals, lighting and the inside "
                "of a section are reversed",
                *info.signedVolume);
  info.warnings.emplace_back(text);
}

std::string MeshInfo::kind() const {
  if (volumeCells > 0) {
    return "volume";
  }
  if (faces == 0 && vertices > 0) {
    return "point cloud";
  }
  return freePoints > 0 ? "surface and points" : "surface";
}

MeshInfo computeMeshInfo(const LoadedMesh& loaded) {
  MeshInfo info = computeMeshInfo(*loaded.mesh);
  info.file = loaded.file;
  info.format = loaded.format;
  info.formatDetail = loaded.formatDetail;
  info.freePoints = info.faces == 0                        ? info.vertices
                    : loaded.vertexCells && !loaded.volume ? info.isolatedVertices
                                                           : 0;
  if (loaded.volume) {
    info.volumeCells = static_cast<std::size_t>(loaded.volume->GetNumberOfCells());
    info.volumePoints = static_cast<std::size_t>(loaded.volume->GetNumberOfPoints());
  }
  info.nonManifoldEdges = loaded.fileNonManifoldEdges;
  info.droppedFaces = loaded.droppedFaces;
  info.nonManifoldFaces = loaded.nonManifoldFaces;
  info.duplicatedVertices = loaded.duplicatedVertices;
  info.normalsFromFile = loaded.normalsFromFile;
  info.colorsFromFile = loaded.colorsFromFile;
  // The file's own normals and colours were parsed beside its points.
  info.memory.parsedArrays +=
      info.vertices * ((loaded.normalsFromFile ? 12 : 0) + (loaded.colorsFromFile ? 3 : 0));
  info.warnings = loaded.warnings;
  info.arrays = summarizeFields(loaded.fields);
  if (info.nonManifoldEdges > 0 || info.nonManifoldFaces > 0) {
    info.closed = false;
    info.volume.reset();
    info.signedVolume.reset();
    info.facesInward = false;
  }
  addOrientationWarning(info);
  return info;
}

} // namespace qv
