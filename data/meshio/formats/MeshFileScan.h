// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a format parser learned about a mesh file before OpenMesh reads it.
// OpenMesh 9.0's readers misbehave on malformed input (heap writes, hangs,
// silent loss), so every file is parsed and checked here first. PLY and STL
// are parsed once into arrays; OBJ, OFF and OM are rewritten into a canonical
// copy in the subset each OpenMesh reader handles correctly.
#include "fields/FieldArray.h"
#include "meshio/formats/MeshArrays.h"
#include "meshio/formats/MeshFormatError.h"

#include <vtkDataSet.h>
#include <vtkSmartPointer.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace qv {

struct MeshFileScan {
  // OBJ, OFF, OM: the normalised bytes OpenMesh reads. PLY, STL: empty; the
  // loader writes the copy from `arrays` only when the direct build refuses.
  std::string canonical;
  std::string canonicalExtension;   // the OpenMesh reader for the copy: obj, off, ply, stl, om
  std::string detail;               // e.g. "binary big-endian PLY", "ASCII STL"
  std::size_t vertices = 0;         // vertex records (STL: distinct corner points)
  std::size_t faces = 0;            // face records
  std::size_t degenerateFaces = 0;  // fewer than 3 distinct vertices: readers drop them
  std::size_t nonManifoldEdges = 0; // edges used by more than two faces
  // Set instead of nonManifoldEdges where counting is costly (a sort of all
  // edges) and a manifold build makes it unnecessary: the loader counts them
  // from `arrays` (countNonManifoldEdges) only when the direct triangle build
  // refuses the mesh.
  bool nonManifoldFromArrays = false;
  std::optional<std::size_t> unreferencedVertices; // used by no kept face (when known)
  bool normals = false;                            // the file carries per-vertex normals
  bool colors = false;                             // ... and per-vertex colours
  // Which vertices the reader fills with a normal or colour (empty: all).
  // OpenMesh's OBJ reader sets them only through face corners.
  std::vector<bool> normalFilled;
  std::vector<bool> colorFilled;
  std::vector<std::string> warnings;
  // PLY and STL: what the file holds, parsed once (STL: the corners merged
  // into vertices by exact position, numbered in order of first use).
  MeshArrays arrays;
  // The file's own arrays (PLY properties beyond position, normal and colour;
  // VTK point and cell data): point fields one tuple per vertex record, cell
  // fields one per face in `arrays`. The loader carries them onto the mesh.
  FieldList fields;
  // A VTK file with 3-D cells: the grid itself, its cells and arrays as VTK
  // read them (the surface above is its outer surface). The section plane
  // cuts through it (a solid section, as ParaView's Clip); null otherwise.
  vtkSmartPointer<vtkDataSet> volume;
  // A VTK file with vertex cells (Verts): its vertices that no face uses
  // are free points, drawn as points beside the surface. (A file with no
  // faces at all is a point cloud whatever it declares.)
  bool vertexCells = false;
};

} // namespace qv
