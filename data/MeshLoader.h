#pragma once
// Reads mesh files through OpenMesh's readers.
#include "Mesh.h"

#include <string>
#include <vector>

namespace qv {

struct LoadedMesh {
  PolyMesh mesh;
  std::string file;
  std::string format; // "obj", "off", "ply", "stl", "om"
  bool normalsFromFile = false;
  bool colorsFromFile = false;
  std::vector<std::string> warnings;
};

// Formats by file extension (lower case, without the dot).
bool isSupportedMeshExtension(const std::string& extension);
std::string meshFileFilter(); // "*.obj *.off *.ply *.stl *.om"

// Loads a mesh; throws MeshLoadError naming the file and the problem.
LoadedMesh loadMesh(const std::string& path);

} // namespace qv
