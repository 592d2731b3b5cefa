// SPDX-License-Identifier: BSD-3-Clause
#include "scene/SceneTime.h"

#include "mesh/MeshBridge.h"
#include "mesh/MeshTransform.h"
#include "meshio/MeshLoadError.h"
#include "scene/SceneColoring.h"
#include "series/SeriesFiles.h"
#include "series/SeriesRange.h"

#include <vtkDataSet.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>

namespace qv {

std::vector<double> sceneTimes(const Scene& scene) {
  std::vector<double> out;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    if (const auto& t = scene.at(i).series) {
      for (const SeriesStep& s : t->listing.steps) {
        out.push_back(s.time);
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool sceneHasSeries(const Scene& scene) {
  for (std::size_t i = 0; i < scene.size(); ++i) {
    if (scene.at(i).series) {
      return true;
    }
  }
  return false;
}

void setSceneDataTime(Scene& scene, double time) {
  if (scene.dataTime_ == time) {
    return;
  }
  scene.dataTime_ = time;
  scene.changed(SceneChange::Kind::Time);
}

namespace {

std::string stepProblem(const SeriesTrack& t, std::size_t step) {
  const SeriesStep& s = t.listing.steps.at(step);
  if (!s.problem.empty()) {
    return s.problem;
  }
  return t.cache->problem(step);
}

std::string timeText(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", t);
  return text;
}

std::string missingMessage(const SeriesListing& l, std::size_t step, const std::string& problem) {
  const SeriesStep& s = l.steps.at(step);
  return printableText(s.file) + ": step " + std::to_string(step) + " (t = " + timeText(s.time) +
         ") is missing: " + problem;
}

// Object `i` towards `step`: shown now when loaded (or waited for), else
// asked for. Appends to `out`.
void towards(Scene& scene, std::size_t i, std::size_t step, bool wait, int direction,
             StepShow& out) {
  const SceneObject& o = scene.at(i);
  SeriesTrack& t = *o.series;
  if (t.shown == step && !t.pending) {
    return;
  }
  if (const std::string p = stepProblem(t, step); !p.empty()) {
    t.pending.reset();
    out.messages.push_back(missingMessage(t.listing, step, p));
    return;
  }
  std::shared_ptr<const StepData> data = t.cache->cached(step);
  if (!data && wait) {
    try {
      data = t.cache->wait(step);
    } catch (const FileError& e) {
      out.messages.push_back(missingMessage(t.listing, step, e.problem()));
      return;
    }
  }
  if (data) {
    t.cache->want(step, direction); // the steps after it, as play goes on
    const std::vector<std::string> m = showStep(scene, i, step, std::move(data));
    out.messages.insert(out.messages.end(), m.begin(), m.end());
    return;
  }
  t.pending = step;
  t.cache->want(step, direction);
  out.pending.push_back(o.id);
}

} // namespace

StepShow showDataTime(Scene& scene, double time, bool wait, int direction) {
  setSceneDataTime(scene, time);
  StepShow out;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    if (const auto& t = scene.at(i).series) {
      towards(scene, i, stepAtTime(t->listing.steps, time), wait, direction, out);
    }
  }
  return out;
}

StepShow showArrivedSteps(Scene& scene) {
  StepShow out;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const auto& t = scene.at(i).series;
    if (t && t->pending) {
      towards(scene, i, *t->pending, false, 1, out);
    }
  }
  return out;
}

std::vector<std::string> showStep(Scene& scene, std::size_t index, std::size_t step,
                                  std::shared_ptr<const StepData> data) {
  SceneObject& o = scene.editable(index);
  SeriesTrack& t = *o.series;
  LoadedMesh m = data->mesh; // the mesh is shared with the cache, the arrays copied
  o.mesh = m.mesh;
  o.polyData = data->polyData;
  o.volume = m.volume;
  o.vertexCells = m.vertexCells;
  o.normalsFromFile = m.normalsFromFile;
  o.colorsFromFile = m.colorsFromFile;
  o.fields = std::move(m.fields);
  o.loadWarnings = t.listing.warnings;
  o.loadWarnings.insert(o.loadWarnings.end(), m.warnings.begin(), m.warnings.end());
  t.shown = step;
  t.pending.reset();
  t.sharesCachedMesh = true;
  // The reference is silent on an object whose steps change under a baked
  // shear or scale: the bake was the user's, so every step gets it (on a
  // copy: the cache keeps the file's step).
  if (o.baked != Mat4(1.0)) {
    o.mesh = std::make_shared<PolyMesh>(*o.mesh);
    applyTransform(*o.mesh, o.baked);
    o.polyData = toPolyData(*o.mesh);
    t.sharesCachedMesh = false;
  }
  scene.changed(SceneChange::Kind::Geometry, o.id);

  return followArrays(scene, index, t.listing.steps[step].file);
}

std::vector<std::string> followArrays(Scene& scene, std::size_t index, const std::string& from) {
  SceneObject& o = scene.editable(index);
  std::vector<std::string> messages;
  const std::string file = std::filesystem::path(from).filename().string();
  if (o.coloring.active()) {
    const Coloring c = o.coloring;
    o.colorField.reset(); // the old step's values: resolved again below
    if (const std::string p = setColoring(scene, index, c); !p.empty()) {
      o.coloring = Coloring{};
      o.coloring.colormap = c.colormap;
      scene.changed(SceneChange::Kind::Coloring, o.id);
      messages.push_back(file + ": not coloured by '" + c.array + "': " + p);
    }
  } else {
    refreshColorField(scene, index);
  }
  if (o.threshold.active()) {
    // Not setThreshold: a step whose values miss the range shows nothing
    // then, which is what a material absent at that time looks like.
    std::string p;
    o.thresholdField = resolveField(scene, index, o.threshold.array, p);
    if (!o.thresholdField) {
      messages.push_back(file + ": no threshold on '" + o.threshold.array + "': " + p);
      o.threshold = Threshold{};
    }
    scene.changed(SceneChange::Kind::Coloring, o.id);
  }
  return messages;
}

std::string fixColorRangeOverSteps(Scene& scene, std::size_t index) {
  const SceneObject& o = scene.at(index);
  if (!o.series || !o.coloring.active()) {
    return "'" + o.name + "' is not a coloured time series";
  }
  FieldRange r;
  try {
    r = rangeOverSteps(o.series->listing, o.coloring.array, o.coloring.component);
  } catch (const FileError& e) {
    return e.what();
  }
  if (!r.valid()) {
    return "no step of '" + o.name + "' has a finite value of '" + o.coloring.array + "'";
  }
  Coloring c = o.coloring;
  c.range = std::array<double, 2>{r.min, r.max > r.min ? r.max : r.min + 1.0};
  return setColoring(scene, index, c);
}

SeriesListing seriesListingOf(const MeshEntry& entry) {
  if (entry.series != SeriesSource::Listing) {
    // Numbered: the path's siblings; Files: the steps (seriesOfFiles).
    return seriesOfFiles(entry.steps.empty() ? std::vector<std::string>{entry.path} : entry.steps);
  }
  std::vector<SeriesListing> all = seriesInFile(entry.path);
  const auto it = std::find_if(all.begin(), all.end(),
                               [&](const SeriesListing& l) { return l.part == entry.part; });
  if (it == all.end()) {
    throw MeshLoadError(entry.path, "has no part '" + entry.part + "'");
  }
  return std::move(*it);
}

OpenedMesh openSeries(const MeshEntry& entry, std::size_t budget) {
  SeriesListing listing = seriesListingOf(entry);
  std::vector<std::string> files;
  files.reserve(listing.steps.size());
  for (const SeriesStep& s : listing.steps) {
    files.push_back(s.file);
  }
  auto track = std::make_shared<SeriesTrack>();
  track->cache = std::make_shared<StepCache>(std::move(files), budget);
  // The first step that loads; the ones before it are missing.
  std::string firstProblem;
  for (std::size_t i = 0; i < listing.steps.size(); ++i) {
    if (!listing.steps[i].problem.empty()) {
      listing.warnings.push_back(missingMessage(listing, i, listing.steps[i].problem));
      continue;
    }
    try {
      OpenedMesh out;
      out.step = track->cache->wait(i);
      out.built = out.step->mesh;
      track->shown = i;
      track->listing = std::move(listing);
      out.series = std::move(track);
      return out;
    } catch (const FileError& e) {
      listing.steps[i].problem = e.problem();
      listing.warnings.push_back(missingMessage(listing, i, e.problem()));
      if (firstProblem.empty()) {
        firstProblem =
            printableText(std::filesystem::path(e.file()).filename().string() + ": " + e.problem());
      }
    }
  }
  throw MeshLoadError(listing.source, "no step of the series can be loaded" +
                                          (firstProblem.empty() ? "" : " (" + firstProblem + ")"));
}

std::string stepLabel(const SceneObject& o) {
  if (!o.series) {
    return {};
  }
  const SeriesTrack& t = *o.series;
  return "step " + std::to_string(t.shown) + " (0.." + std::to_string(t.listing.steps.size() - 1) +
         "), t = " + timeText(t.shownTime());
}

} // namespace qv
