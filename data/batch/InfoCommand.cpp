// SPDX-License-Identifier: BSD-3-Clause
#include "batch/InfoCommand.h"

#include "batch/SeriesInfo.h"
#include "meshio/MeshInfoJson.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"
#include "scene/FileObjects.h"
#include "scene/MeshBuild.h"
#include "scene/SceneColoring.h"

#include <map>
#include <nlohmann/json.hpp>

namespace qv {

int runInfoCommand(const std::vector<std::string>& files, std::ostream& out, std::ostream& err,
                   const Coloring& coloring, bool series) {
  const std::string& colorBy = coloring.array;
  auto all = nlohmann::ordered_json::array();
  bool failed = false;
  std::vector<MeshInfo> infos;
  std::map<std::size_t, nlohmann::ordered_json> seriesJson; // info index -> its series
  Scene scene;                     // the meshes, in place, when a computed field is asked for
  std::vector<std::string> opened; // the file of each info, a multiblock's blocks one by one
  std::vector<std::string> given = files;
  if (series && !files.empty()) {
    given = {files.front()}; // one series of all of them
  }
  for (const std::string& path : given) {
    std::string file = path;
    try {
      const std::vector<MeshEntry> objects =
          series ? std::vector<MeshEntry>{seriesEntryForFiles(files)} : objectsInFile(path);
      const bool block = objects.size() > 1 || objects.front().path != path;
      for (const MeshEntry& object : objects) {
        file = object.path;
        if (object.series != SeriesSource::None) {
          // A series is listed with its steps; its first step's statistics
          // are the object's (the colouring's range is over every step).
          nlohmann::ordered_json j = seriesInfoJson(object);
          seriesJson.emplace(infos.size(), j);
          file = j["step_list"][0]["file"].get<std::string>();
          for (const auto& step : j["step_list"]) {
            if (!step.contains("missing")) {
              file = step["file"].get<std::string>();
              break;
            }
          }
        }
        LoadedMesh loaded = loadMesh(file);
        infos.push_back(computeMeshInfo(loaded));
        if (block) {
          infos.back().block = object.name;
        }
        opened.push_back(file);
        if (!colorBy.empty()) {
          OpenedMesh opened;
          opened.built = std::move(loaded);
          addOpened(scene, file, file, std::move(opened));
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
  for (std::size_t i = 0; i < infos.size(); ++i) {
    all.push_back(meshInfoToJson(infos[i]));
    if (const auto it = seriesJson.find(i); it != seriesJson.end()) {
      all.back()["series"] = it->second;
    }
  }
  // Replacement of invalid UTF-8 in file names keeps the output valid JSON.
  out << all.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << '\n';
  return 0;
}

} // namespace qv
