// SPDX-License-Identifier: BSD-3-Clause
#include "batch/SeriesInfo.h"

#include "fields/FieldStats.h"
#include "meshio/MeshInfo.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"
#include "scene/SceneTime.h"
#include "series/SeriesFiles.h"

#include <algorithm>
#include <map>

namespace qv {
namespace {

const char* kindName(SeriesListing::Kind k) {
  switch (k) {
  case SeriesListing::Kind::Collection:
    return "pvd";
  case SeriesListing::Kind::FileSeries:
    return "file series";
  case SeriesListing::Kind::Numbered:
    return "numbered files";
  case SeriesListing::Kind::Files:
    break;
  }
  return "files";
}

} // namespace

nlohmann::ordered_json seriesInfoJson(const MeshEntry& entry) {
  const SeriesListing l = seriesListingOf(entry);
  auto steps = nlohmann::ordered_json::array();
  // name + association -> the range over the steps, and the steps it is on.
  std::map<std::pair<std::string, std::string>, std::pair<FieldSummary, std::size_t>> arrays;
  std::size_t loaded = 0;
  std::string firstProblem;
  for (std::size_t i = 0; i < l.steps.size(); ++i) {
    const SeriesStep& s = l.steps[i];
    nlohmann::ordered_json j = {{"step", i}, {"file", s.file}, {"time", s.time}};
    std::string problem = s.problem;
    if (problem.empty()) {
      try {
        const LoadedMesh m = loadMesh(s.file);
        const MeshInfo info = computeMeshInfo(m);
        j["vertices"] = info.vertices;
        j["faces"] = info.faces;
        if (info.volumeCells > 0) {
          j["cells"] = info.volumeCells;
        }
        for (const FieldSummary& f : summarizeFields(m.fields)) {
          auto key = std::make_pair(f.name, std::string(associationName(f.association)));
          auto [it, fresh] = arrays.emplace(key, std::make_pair(f, std::size_t{0}));
          FieldRange& r = it->second.first.range;
          if (!fresh && f.range.valid() && r.valid()) {
            r.min = std::min(r.min, f.range.min);
            r.max = std::max(r.max, f.range.max);
          } else if (!fresh && f.range.valid()) {
            r = f.range;
          }
          ++it->second.second;
        }
        ++loaded;
      } catch (const FileError& e) {
        problem = e.problem();
      }
    }
    if (!problem.empty()) {
      j["missing"] = problem;
      firstProblem = firstProblem.empty() ? s.file + ": " + problem : firstProblem;
    }
    steps.push_back(std::move(j));
  }
  if (loaded == 0) {
    throw MeshLoadError(l.source, "no step of the series can be loaded (" + firstProblem + ")");
  }
  auto ranges = nlohmann::ordered_json::array();
  for (const auto& [key, value] : arrays) {
    const FieldRange& r = value.first.range;
    ranges.push_back({{"name", key.first},
                      {"association", key.second},
                      {"components", value.first.components},
                      {"range", r.valid() ? nlohmann::ordered_json::array({r.min, r.max})
                                          : nlohmann::ordered_json(nullptr)},
                      {"steps", value.second}});
  }
  nlohmann::ordered_json out = {
      {"name", entry.name}, {"kind", kindName(l.kind)}, {"source", l.source}};
  if (!l.part.empty()) {
    out["part"] = l.part;
  }
  const auto missing = static_cast<std::size_t>(l.steps.size() - loaded);
  out["steps"] = l.steps.size();
  out["missing_steps"] = missing;
  out["time_range"] = {l.steps.front().time, l.steps.back().time};
  out["warnings"] = l.warnings;
  out["step_list"] = std::move(steps);
  out["arrays_over_all_steps"] = std::move(ranges);
  return out;
}

} // namespace qv
