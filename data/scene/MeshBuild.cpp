// SPDX-License-Identifier: BSD-3-Clause
#include "scene/MeshBuild.h"

#include "mesh/MeshBridge.h"

#include <vtkPolyData.h>

#include <algorithm>
#include <mutex>

namespace qv {

namespace {
std::mutex gateMutex;
std::shared_future<void> gate; // see MeshBuild::setGate
} // namespace

void MeshBuild::setGate(std::shared_future<void> g) {
  const std::lock_guard<std::mutex> lock(gateMutex);
  gate = std::move(g);
}

MeshBuild::MeshBuild(MeshDraft draft, bool whenAsked) : whenAsked_(whenAsked) {
  std::shared_future<void> wait;
  {
    const std::lock_guard<std::mutex> lock(gateMutex);
    wait = gate;
  }
  result_ = std::async(whenAsked ? std::launch::deferred : std::launch::async,
                       [d = std::move(draft), wait]() mutable {
                         if (wait.valid()) {
                           wait.wait();
                         }
                         return buildLoadedMesh(std::move(d));
                       });
}

MeshBuild::~MeshBuild() {
  if (result_.valid() && !whenAsked_) { // (waiting on a deferred one would run it)
    result_.wait();
  }
}

bool MeshBuild::ready() const {
  // A build run when asked is not ready until then (wait_for says deferred).
  return !result_.valid() || result_.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

LoadedMesh MeshBuild::take() {
  return result_.get();
}

namespace {

// The file's colours are drawn (as the build keeps them).
bool draftColors(const MeshDraft& d) {
  return d.scan.colors && d.scan.arrays.colors.size() == 3 * d.scan.arrays.vertexCount();
}

vtkSmartPointer<vtkPolyData> draftPolyData(const MeshDraft& d) {
  const MeshArrays& a = d.scan.arrays;
  return toPolyData(a.points.data(), a.vertexCount(), a.faceIndices.data(), a.faceCount(),
                    d.vertexNormals.data(), draftColors(d) ? a.colors.data() : nullptr);
}

void adopt(SceneObject& o, LoadedMesh& m) {
  o.mesh = std::move(m.mesh);
  o.volume = m.volume;
  o.vertexCells = m.vertexCells;
  o.normalsFromFile = m.normalsFromFile;
  o.colorsFromFile = m.colorsFromFile;
  o.loadWarnings = m.warnings;
  o.fields = std::move(m.fields);
}

} // namespace

OpenedMesh openMesh(const std::string& path) {
  OpenedMesh out;
  out.draft = readMeshDraft(path);
  if (!out.draft.drawable()) {
    out.built = buildLoadedMesh(std::move(out.draft));
    out.draft = MeshDraft{};
  }
  return out;
}

void adoptOpened(SceneObject& o, OpenedMesh opened) {
  LoadedMesh& m = *opened.built;
  o.format = m.format;
  adopt(o, m);
  o.series = std::move(opened.series);
  o.polyData = opened.step ? opened.step->polyData : toPolyData(*o.mesh);
  if (o.series) {
    const std::vector<std::string>& w = o.series->listing.warnings;
    o.loadWarnings.insert(o.loadWarnings.begin(), w.begin(), w.end());
  }
}

std::size_t addOpened(Scene& scene, std::string name, std::string file, OpenedMesh opened) {
  if (!opened.built) {
    return addDraft(scene, std::move(name), std::move(file), std::move(opened.draft),
                    opened.buildWhenAsked);
  }
  auto o = std::make_unique<SceneObject>();
  o->name = std::move(name);
  o->file = std::move(file);
  adoptOpened(*o, std::move(opened));
  return scene.add(std::move(o));
}

std::size_t addDraft(Scene& scene, std::string name, std::string file, MeshDraft draft,
                     bool buildWhenAsked) {
  if (!draft.drawable()) {
    OpenedMesh built;
    built.built = buildLoadedMesh(std::move(draft));
    return addOpened(scene, std::move(name), std::move(file), std::move(built));
  }
  const std::string format = draft.format;
  vtkSmartPointer<vtkPolyData> polyData = draftPolyData(draft);
  const bool colors = draftColors(draft);
  std::vector<std::string> warnings = draft.scan.warnings;
  warnings.insert(warnings.end(), draft.normalWarnings.begin(), draft.normalWarnings.end());
  const bool normals = draft.normalsFromFile;
  const vtkSmartPointer<vtkDataSet> volume = draft.scan.volume;
  // The polydata first: the build takes the arrays it was made from.
  auto o = std::make_unique<SceneObject>();
  o->volume = volume;
  o->vertexCells = draft.scan.vertexCells;
  o->build = std::make_shared<MeshBuild>(std::move(draft), buildWhenAsked);
  o->name = std::move(name);
  o->file = std::move(file);
  o->format = format;
  o->polyData = std::move(polyData);
  o->normalsFromFile = normals;
  o->colorsFromFile = colors;
  o->loadWarnings = std::move(warnings);
  return scene.add(std::move(o));
}

bool meshBuildPending(const SceneObject& o) {
  return o.meshState() == MeshState::Building;
}

BuildFinish finishMeshBuild(Scene& scene, std::size_t index) {
  BuildFinish out;
  SceneObject& o = scene.editable(index);
  if (!o.build) {
    return out;
  }
  std::shared_ptr<MeshBuild> build = std::move(o.build);
  LoadedMesh m = build->take(); // throws: the object keeps its draft, without a build
  out.finished = true;
  for (const std::string& w : m.warnings) {
    if (std::find(o.loadWarnings.begin(), o.loadWarnings.end(), w) == o.loadWarnings.end()) {
      out.warnings.push_back(w);
    }
  }
  const bool same = m.matchesDraft;
  adopt(o, m);
  if (!same) {
    o.polyData = toPolyData(*o.mesh);
    out.polyDataReplaced = true;
  }
  scene.changed(SceneChange::Kind::MeshBuilt, o.id);
  return out;
}

} // namespace qv
