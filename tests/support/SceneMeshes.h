// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Meshes put into a scene as a loader puts a file's: with their arrays and
// the file's colours flag (Scene's objects change only through its edits).
#include "scene/Scene.h"

#include <memory>
#include <string>
#include <utility>

namespace qvtest {

inline std::size_t addWithArrays(qv::Scene& scene, const std::string& name,
                                 std::shared_ptr<qv::PolyMesh> mesh, qv::FieldList fields,
                                 bool colorsFromFile = false, const std::string& file = {}) {
  auto o = std::make_unique<qv::SceneObject>();
  o->name = name;
  o->file = file;
  o->format = file.empty() ? "generated" : "file";
  o->mesh = std::move(mesh);
  o->fields = std::move(fields);
  o->colorsFromFile = colorsFromFile;
  return scene.add(std::move(o));
}

inline std::size_t addWithArrays(qv::Scene& scene, const std::string& name, qv::PolyMesh mesh,
                                 qv::FieldList fields, bool colorsFromFile = false) {
  return addWithArrays(scene, name, std::make_shared<qv::PolyMesh>(std::move(mesh)),
                       std::move(fields), colorsFromFile);
}

} // namespace qvtest
