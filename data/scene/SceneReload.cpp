// SPDX-License-Identifier: BSD-3-Clause
#include "scene/SceneReload.h"

#include "scene/MeshBuild.h"
#include "scene/SceneTime.h"
#include "scene/SessionScene.h"
#include "series/SeriesFiles.h"

#include <filesystem>

namespace qv {

std::vector<std::string> reloadObject(Scene& scene, std::size_t index) {
  const SceneObject& before = scene.at(index);
  if (before.file.empty()) {
    return {}; // a made shape: nothing on disk
  }
  OpenedMesh opened = openSessionMesh(meshEntryFor(before)); // throws: nothing changed yet
  if (!opened.built) {
    opened.built = buildLoadedMesh(std::move(opened.draft));
  }
  SceneObject& o = scene.editable(index);
  adoptOpened(o, std::move(opened));
  o.build.reset();
  o.baked = Mat4(1.0);
  o.preview = Mat4(1.0);
  scene.changed(SceneChange::Kind::Geometry, o.id);
  std::vector<std::string> messages = followArrays(scene, index, o.file);
  if (o.series && scene.dataTime()) {
    // The step in effect at the time shown, of the series as it is now.
    for (const std::string& s : showDataTime(scene, *scene.dataTime(), true).messages) {
      messages.push_back(s);
    }
  }
  return messages;
}

std::vector<std::string> watchedPaths(const SceneObject& o) {
  std::vector<std::string> out;
  if (o.file.empty()) {
    return out;
  }
  out.push_back(o.file);
  if (!o.series) {
    return out;
  }
  const SeriesListing& l = o.series->listing;
  for (const SeriesStep& s : l.steps) {
    if (s.problem.empty()) {
      out.push_back(s.file);
    }
  }
  if (l.kind == SeriesListing::Kind::Numbered) {
    out.push_back(std::filesystem::path(l.source).parent_path().string());
  }
  return out;
}

} // namespace qv
