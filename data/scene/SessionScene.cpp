// SPDX-License-Identifier: BSD-3-Clause
#include "scene/SessionScene.h"

#include "mesh/Primitives.h"
#include "scene/SceneColoring.h"
#include "scene/SceneThreshold.h"
#include "scene/SceneTime.h"

#include <filesystem>
#include <map>
#include <utility>

namespace qv {
namespace {

// The objects a file can name: from a file, or the shape quatview makes.
bool reopenable(const SceneObject& o) {
  return !o.file.empty() || o.format == kGeneratedFormat;
}

// Key frames and measurements with their ids mapped by `ids`; keys for ids
// it does not have dropped (a measurement with such an end too).
void remapReferences(Session& s, const std::map<ObjectId, ObjectId>& ids) {
  for (Keyframe& k : s.keyframes) {
    std::map<ObjectId, Mat4> objects;
    for (const auto& [id, matrix] : k.objects) {
      if (const auto it = ids.find(id); it != ids.end()) {
        objects.emplace(it->second, matrix);
      }
    }
    k.objects = std::move(objects);
  }
  std::vector<Measurement> kept;
  for (Measurement m : s.measurements) {
    const auto a = ids.find(m.a.object), b = ids.find(m.b.object);
    if (a != ids.end() && b != ids.end()) {
      m.a.object = a->second;
      m.b.object = b->second;
      kept.push_back(std::move(m));
    }
  }
  s.measurements = std::move(kept);
}

} // namespace

std::string objectNameForFile(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

OpenedMesh makeGeneratedMesh() {
  OpenedMesh out;
  out.built = LoadedMesh{};
  out.built->mesh = std::make_shared<PolyMesh>(makeTrefoilKnot());
  out.built->format = kGeneratedFormat;
  return out;
}

OpenedMesh openSessionMesh(const MeshEntry& entry) {
  // validateSession() allows no shape but the trefoil.
  if (entry.series != SeriesSource::None) {
    return openSeries(entry, stepCacheBudget());
  }
  return entry.generated.empty() ? openMesh(entry.path) : makeGeneratedMesh();
}

void bindSession(Scene& scene, Session& session, const std::vector<ObjectId>& ids) {
  std::map<ObjectId, ObjectId> toScene;
  for (std::size_t i = 0; i < session.meshes.size() && i < ids.size(); ++i) {
    toScene.emplace(session.meshes[i].id, ids[i]);
    session.meshes[i].id = ids[i];
    scene.setClipped(ids[i], session.meshes[i].clipped);
  }
  remapReferences(session, toScene);
  scene.setMeasurements(session.measurements);
}

std::vector<std::string> thresholdAsSession(Scene& scene, const Session& session,
                                            const std::optional<Threshold>& override) {
  std::vector<std::string> problems;
  const auto keep = [&](std::size_t i, const Threshold& t) {
    if (const std::string problem = setThreshold(scene, i, t); !problem.empty()) {
      const SceneObject& o = scene.at(i);
      problems.push_back((o.file.empty() ? o.name : o.file) + ": " + problem);
    }
  };
  for (std::size_t i = 0; override && i < scene.size(); ++i) {
    keep(i, *override);
  }
  for (const MeshEntry& m : session.meshes) {
    if (const auto i = scene.indexOf(m.id); !override && i && m.threshold.active()) {
      keep(*i, m.threshold);
    }
  }
  return problems;
}

std::vector<std::string> colorAsSession(Scene& scene, const Session& session,
                                        const std::optional<Coloring>& override) {
  std::vector<std::string> problems;
  const auto color = [&](std::size_t i, const Coloring& c) {
    if (const std::string problem = setColoring(scene, i, c); !problem.empty()) {
      const SceneObject& o = scene.at(i);
      problems.push_back((o.file.empty() ? o.name : o.file) + ": " + problem);
    }
  };
  if (override) {
    for (std::size_t i = 0; i < scene.size(); ++i) {
      color(i, *override);
    }
    return problems;
  }
  for (const MeshEntry& m : session.meshes) {
    if (const auto i = scene.indexOf(m.id); i && m.coloring.active()) {
      color(*i, m.coloring);
    }
  }
  return problems;
}

namespace {
// How a session reopens a series object: as the listing it came from.
void seriesEntry(const SeriesTrack& t, MeshEntry& m) {
  switch (t.listing.kind) {
  case SeriesListing::Kind::Collection:
  case SeriesListing::Kind::FileSeries:
    m.series = SeriesSource::Listing;
    m.path = t.listing.source;
    m.part = t.listing.part;
    break;
  case SeriesListing::Kind::Numbered:
    m.series = SeriesSource::Numbered;
    m.path = t.listing.source;
    break;
  case SeriesListing::Kind::Files:
    m.series = SeriesSource::Files;
    m.path = t.listing.source;
    for (const SeriesStep& s : t.listing.steps) {
      m.steps.push_back(s.file);
    }
    break;
  }
}
} // namespace

MeshEntry meshEntryFor(const SceneObject& o) {
  MeshEntry m(o.name, o.file, o.clipped, o.coloring);
  m.threshold = o.threshold;
  if (o.series) {
    seriesEntry(*o.series, m);
  }
  if (o.file.empty()) {
    m.generated = kGeneratedTrefoil; // the one shape quatview makes
  }
  return m;
}

Session sessionForFile(const Session& session, const Scene& scene) {
  Session out = session;
  out.meshes.clear();
  out.measurements = scene.measurements();
  std::map<ObjectId, ObjectId> toFile;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const SceneObject& o = scene.at(i);
    if (!reopenable(o)) {
      continue;
    }
    MeshEntry m = meshEntryFor(o);
    m.id = out.meshes.size() + 1;
    toFile.emplace(o.id, m.id);
    out.meshes.push_back(std::move(m));
  }
  remapReferences(out, toFile);
  return out;
}

} // namespace qv
