// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Statistics of a mesh: counts, face sizes, bounds, area, volume and the
// topology checks quatview's "info" reports.
#include "fields/FieldStats.h"
#include "mesh/Mesh.h"
#include "meshio/MeshLoader.h"

#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace qv {

struct MeshInfo {
  std::string file;
  std::string block; // the object's name when the file is a multiblock's block ("case/fluid")
  // A volume file's 3-D grid, kept beside its surface for the section plane
  // (LoadedMesh::volume): its cells and points; 0 for a surface.
  std::size_t volumeCells = 0;
  std::size_t volumePoints = 0;
  // The vertices drawn as points: all of a file with no faces (a point
  // cloud), the unused ones of a file with vertex cells (VTK Verts).
  std::size_t freePoints = 0;
  // "surface", "volume", "point cloud" or "surface and points".
  std::string kind() const;
  std::string format;       // "obj", ... ("" for a generated mesh)
  std::string formatDetail; // "binary big-endian PLY", ...
  std::size_t vertices = 0;
  std::size_t faces = 0;
  std::size_t edges = 0;
  std::map<std::size_t, std::size_t> faceSizes; // vertices per face -> number of faces
  std::optional<std::array<double, 6>> bounds;  // xmin, xmax, ymin, ymax, zmin, zmax
  std::optional<std::array<double, 3>> center;  // of the bounds
  double area = 0.0;
  std::optional<double> volume; // only for closed meshes: |signed volume| (divergence theorem)
  // Closed meshes: the divergence theorem's sum, negative when the faces are
  // wound clockwise seen from outside (they point inward).
  std::optional<double> signedVolume;
  bool facesInward = false;
  bool closed = false; // no boundary edges, nothing non-manifold, at least one face
  std::size_t boundaryEdges = 0;
  std::size_t boundaryLoops = 0;
  std::size_t nonManifoldEdges = 0;    // edges of more than two faces, counted in the file
  std::size_t nonManifoldVertices = 0; // vertices whose faces do not form one fan
  std::size_t isolatedVertices = 0;
  std::size_t droppedFaces = 0;       // degenerate faces the reader dropped
  std::size_t nonManifoldFaces = 0;   // faces OpenMesh re-added on duplicated vertices
  std::size_t duplicatedVertices = 0; // vertices it added for them
  long long eulerCharacteristic = 0;  // V - E + F
  bool normalsFromFile = false;
  bool colorsFromFile = false;
  std::vector<std::string> warnings;
  std::vector<FieldSummary> arrays; // the file's arrays, then any computed field asked for
  // What holding the surface costs, in bytes: the flat arrays a file is
  // parsed into (points, file normals and colours, face corners: what its
  // first frame is drawn from), the polydata VTK draws, and OpenMesh's
  // halfedge mesh (its connectivity and every property), which only
  // statistics, curvature, Apply and Save need.
  struct Memory {
    std::size_t parsedArrays = 0;
    std::size_t drawnSurface = 0;
    std::size_t halfedgeMesh = 0;
  };
  Memory memory;
};

// Geometry and topology of a mesh in memory (a generated one, say).
MeshInfo computeMeshInfo(const PolyMesh& mesh);
// The same for a loaded file, plus what its validation found (non-manifold
// edges exist only in the file: OpenMesh cannot represent them).
MeshInfo computeMeshInfo(const LoadedMesh& loaded);
// Adds the warning a closed mesh with inward faces gets (both of the above
// call it).
void addOrientationWarning(MeshInfo& info);

} // namespace qv
