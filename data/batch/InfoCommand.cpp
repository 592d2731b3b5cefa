// SPDX-License-Identifier: BSD-3-Clause
#include "batch/InfoCommand.h"

#include "meshio/MeshInfoJson.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"
#include "scene/FileObjects.h"
#include "scene/MeshBuild.h"
#include "scene/SceneColoring.h"

#include <nlohmann/json.hpp>

namespace qv {

int runInfoCommand(const std::vector<std::string>& files, std::ostream& out, std::ostream& err,
                   const Coloring& coloring) {
  const std::string& colorBy = coloring.array;
  auto all = nlohmann::ordered_json::array();
  bool failed = false;
  std::vector<MeshInfo> infos;
  Scene scene;                     // the meshes, in place, when a computed field is asked for
  std::vector<std::string> opened; // the file of each info, a multiblock's blocks one by one
  for (const std::string& given : files) {
    std::string file = given;
    try {
      const std::vector<MeshEntry> objects = objectsInFile(given);
      const bool block = objects.size() > 1 || objects.front().path != given;
      for (const MeshEntry& object : objects) {
        file = object.path;
        LoadedMesh loaded = loadMesh(file);
        infos.push_back(computeMeshInfo(loaded));
        if (block) {
          infos.back().block = object.name;
        }
        opened.push_back(file);
        if (!colorBy.empty()) {
          addOpened(scene, file, file, OpenedMesh{{}, std::move(loaded)});
        }
      }
    } catch (const MeshLoadError& e) {
      err << "quatview: " << e.what() << '\n';
      failed = true;
    } catch (const std::exception& e) {
      err << "quatview: " << file << ": cannot compute its statistics (" << e.what() << ")\n";
      failed = true;
    }
  }
  if (failed) {
    return 1;
  }
  for (std::size_t i = 0; i < scene.size(); ++i) {
    std::string problem;
    const auto field = resolveField(scene, i, colorBy, problem);
    if (!field) {
      err << "quatview: " << opened[i] << ": " << problem << '\n';
      return 1;
    }
    const bool own = findField(scene.at(i).fields, colorBy) != nullptr;
    if (!own) {
      FieldSummary s = summarizeFields({*field}).front();
      s.computed = true;
      infos[i].arrays.push_back(std::move(s));
    }
    for (FieldSummary& s : infos[i].arrays) {
      if (s.name == colorBy) {
        s.scale = colorScale(coloring, *field); // the range the colouring draws
      }
    }
  }
  for (const MeshInfo& info : infos) {
    all.push_back(meshInfoToJson(info));
  }
  // Replacement of invalid UTF-8 in file names keeps the output valid JSON.
  out << all.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << '\n';
  return 0;
}

} // namespace qv
