// SPDX-License-Identifier: BSD-3-Clause
#include "scene/SceneMeshSave.h"

#include "fileio/FileNames.h"
#include "mesh/MeshTransform.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshWriter.h"
#include "scene/MeshBuild.h"

#include <filesystem>
#include <set>
#include <stdexcept>

namespace qv {
namespace {

// The arrays an object is saved with: its file's, then the field it is
// coloured by when that is computed (a file's array is there already).
FieldList arraysOf(const SceneObject& o) {
  FieldList fields = o.fields;
  if (o.colorField && !findField(fields, o.colorField->name)) {
    fields.push_back(*o.colorField);
  }
  return fields;
}

} // namespace

std::vector<std::string> saveSceneMeshes(Scene& scene, const std::string& target,
                                         std::vector<std::string>& warnings) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool folder = (!target.empty() && target.back() == '/') || fs::is_directory(target, ec);
  if (!folder && scene.size() != 1) {
    throw std::invalid_argument("--save-mesh " + target + " names one file for " +
                                std::to_string(scene.size()) +
                                " meshes: give a folder (DIR/) for one file each");
  }
  if (folder) {
    fs::create_directories(target, ec); // a failure is the save's error, naming the file
  }
  std::vector<std::string> written;
  std::set<std::string> stems; // distinct names may share a safe stem: never overwrite
  for (std::size_t i = 0; i < scene.size(); ++i) {
    finishMeshBuild(scene, i);
    const SceneObject& o = scene.at(i);
    if (!o.mesh) {
      throw std::invalid_argument(o.name + " has no mesh to save");
    }
    std::string stem = safeFileStem(o.name);
    for (int k = 2; folder && !stems.insert(stem).second; ++k) {
      stem = safeFileStem(o.name) + "-" + std::to_string(k);
    }
    const std::string path = folder ? (fs::path(target) / (stem + ".vtp")).string() : target;
    PolyMesh mesh = *o.mesh;
    applyTransform(mesh, o.matrix);
    const FieldList fields = arraysOf(o);
    const std::string ext = meshExtension(path);
    const std::vector<std::string> lost = fieldsNotKept(ext, fields);
    if (!lost.empty()) {
      std::string names;
      for (const std::string& n : lost) {
        names += (names.empty() ? "" : ", ") + n;
      }
      // PLY loses vector arrays and names its own properties take (x, red, ...).
      warnings.push_back(path +
                         (ext == "ply"
                              ? " keeps the scalar arrays only, not (" + names + ")"
                              : " keeps the geometry only, not its arrays (" + names + ")") +
                         ": .vtp and .vtu keep them");
    }
    saveMesh(mesh, path, SaveOptions{}, fields);
    written.push_back(path);
  }
  return written;
}

} // namespace qv
