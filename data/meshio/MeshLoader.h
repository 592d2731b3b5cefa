#pragma once
// Reads mesh files through OpenMesh's readers, after validating them: every
// file is parsed and checked first (MeshValidator), OpenMesh reads a canonical
// copy, and what it made is compared with what the file declared.
#include "fields/FieldArray.h"
#include "mesh/Mesh.h"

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

  // What the file declared and what OpenMesh made of it (for statistics).
  std::size_t fileVertices = 0;         // vertex records (STL: distinct corner points)
  std::size_t fileFaces = 0;            // face records
  std::size_t droppedFaces = 0;         // faces the reader could not add (degenerate)
  std::size_t nonManifoldFaces = 0;     // faces re-added on duplicated vertices
  std::size_t duplicatedVertices = 0;   // vertices OpenMesh added for them
  std::size_t fileNonManifoldEdges = 0; // edges used by more than two faces in the file
};

// Formats by file extension (lower case, without the dot).
bool isSupportedMeshExtension(const std::string& extension);
std::vector<std::string>
supportedMeshExtensions();    // {"obj", "off", "ply", "stl", "om", "vtp", ...}
std::string meshFileFilter(); // "*.obj *.off *.ply *.stl *.om *.vtp ..."
// What saveMesh writes: the readable formats but the legacy .vtk and .vtu.
bool isWritableMeshExtension(const std::string& extension);
std::string writableMeshFileFilter();
// The lower-case extension of a path without the dot ("" when it has none).
std::string meshExtension(const std::string& path);

// Loads a mesh; throws MeshLoadError naming the file and the problem, never
// anything else. Never trusts header counts, so memory stays proportional to
// the file's size.
LoadedMesh loadMesh(const std::string& path);

} // namespace qv
