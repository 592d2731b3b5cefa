// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The public meshes beside the checkout (../shared/meshes: OBJ and PLY from
// public sources), each saved as binary PLY and as STL: the formats a file
// is drawn from before its build. Header-only: QUATVIEW_SHARED_DIR is a test
// executable's definition.
#include "MeshFiles.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshWriter.h"

#include <filesystem>
#include <string>
#include <vector>

namespace qvtest {

inline std::filesystem::path publicMeshDir() {
  return std::filesystem::path(QUATVIEW_SHARED_DIR) / "meshes";
}

// The saved files in `dir`, two per public mesh; empty when there are none
// (the caller skips with a message).
inline std::vector<std::string> publicMeshesAsPlyAndStl(const TempDir& dir) {
  std::vector<std::string> files;
  if (!std::filesystem::is_directory(publicMeshDir())) {
    return files;
  }
  for (const auto& entry : std::filesystem::directory_iterator(publicMeshDir())) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".obj" && ext != ".ply") {
      continue;
    }
    const qv::LoadedMesh m = qv::loadMesh(entry.path().string());
    for (const char* as : {".ply", ".stl"}) {
      files.push_back(dir.file(entry.path().stem().string() + as));
      qv::saveMesh(*m.mesh, files.back());
    }
  }
  return files;
}

} // namespace qvtest
