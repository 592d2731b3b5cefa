// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Reads mesh files into OpenMesh's halfedge mesh. Every file is parsed and
// checked first by its format's parser (MeshFormats.h, meshio/formats), into
// flat arrays. Plain triangle meshes (PLY, STL, VTK) go from those arrays
// straight into the halfedge build (DirectBuild.h); anything else, or what
// that build refuses, is written as a canonical copy for OpenMesh's reader
// (CanonicalCopy.h), and what OpenMesh made is compared with what the file
// declared. readMeshDraft stops after the parse, so a first frame can be
// drawn from the arrays while buildLoadedMesh runs.
#include "fields/FieldArray.h"
#include "mesh/Mesh.h"
#include "meshio/formats/MeshFileScan.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace qv {

struct LoadedMesh {
  // Shared, not a value: OpenMesh meshes have no move constructor, so every
  // hand-over of a value would copy the whole mesh (twice into a Scene).
  std::shared_ptr<PolyMesh> mesh = std::make_shared<PolyMesh>();
  std::string file;
  std::string format;       // "obj", "off", "ply", "stl", "om", "vtp", "vtk", "vtu"
  std::string formatDetail; // e.g. "binary big-endian PLY", "ASCII STL"
  bool normalsFromFile = false;
  bool colorsFromFile = false;
  std::vector<std::string> warnings;
  // The file's arrays (PLY extra properties, VTK point and cell data), one
  // tuple per vertex or face of `mesh`.
  FieldList fields;
  // The 3-D cells of a volume file, in the file's coordinates
  // (MeshFileScan::volume); null for a surface.
  vtkSmartPointer<vtkDataSet> volume;
  // The file has vertex cells (MeshFileScan::vertexCells).
  bool vertexCells = false;

  // What the file declared and what OpenMesh made of it (for statistics).
  std::size_t fileVertices = 0;         // vertex records (STL: distinct corner points)
  std::size_t fileFaces = 0;            // face records
  std::size_t droppedFaces = 0;         // faces the reader could not add (degenerate)
  std::size_t nonManifoldFaces = 0;     // faces re-added on duplicated vertices
  std::size_t duplicatedVertices = 0;   // vertices OpenMesh added for them
  std::size_t fileNonManifoldEdges = 0; // edges used by more than two faces in the file
  // The mesh has its draft's vertices and faces in the draft's order, with
  // its normals: what toPolyData(draft) drew is what toPolyData(*mesh) draws.
  bool matchesDraft = false;
};

// A validated file before OpenMesh's build: everything the first frame needs
// (readMeshDraft), then everything else (buildLoadedMesh), so a window or a
// batch run draws while the halfedge structure is built on another thread.
struct MeshDraft {
  std::string file;
  std::string format;
  MeshFileScan scan;
  // Drawable drafts only (drawable()): vertex normals settled as the build
  // settles them (the file's, normalized, or computed), which the build then
  // takes as they are. (Face normals, which nothing draws, are made on the
  // built mesh: held here they raised the peak memory by 12 bytes a face.)
  std::vector<float> vertexNormals;
  bool normalsFromFile = false;
  std::vector<std::string> normalWarnings;

  // Flat triangles the direct build takes in their order (PLY, STL and VTK
  // triangle meshes with no degenerate face): toPolyData(draft) is then the
  // mesh's picture before the mesh exists. The build may still refuse it
  // (a non-manifold edge); LoadedMesh::matchesDraft says which.
  bool drawable() const;
};

// Formats by file extension (lower case, without the dot), from the format
// table (MeshFormats.h).
bool isSupportedMeshExtension(const std::string& extension);
std::vector<std::string>
supportedMeshExtensions();    // {"obj", "off", "ply", "stl", "om", "vtp", ...}
std::string meshFileFilter(); // "*.obj *.off *.ply *.stl *.om *.vtp ..."
// What saveMesh writes: the formats whose table row says so (not the legacy
// .vtk, the structured, parallel or multiblock ones).
bool isWritableMeshExtension(const std::string& extension);
std::string writableMeshFileFilter();
// The lower-case extension of a path without the dot ("" when it has none).
std::string meshExtension(const std::string& path);

// Loads a mesh; throws MeshLoadError naming the file and the problem, never
// anything else. Never trusts header counts, so memory stays proportional to
// the file's size. The same as buildLoadedMesh(readMeshDraft(path)).
LoadedMesh loadMesh(const std::string& path);

// Reads and validates the file (every check that can refuse it but
// OpenMesh's own read of an OBJ, OFF or OM copy); a drawable draft also
// gets its normals. Throws MeshLoadError.
MeshDraft readMeshDraft(const std::string& path);
// Builds the OpenMesh mesh from a draft (any thread: it touches nothing
// shared). Throws MeshLoadError.
LoadedMesh buildLoadedMesh(MeshDraft draft);

} // namespace qv
