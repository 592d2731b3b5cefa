// SPDX-License-Identifier: BSD-3-Clause
#include "batch/StateDump.h"

#include "math/Transforms.h"
#include "session/CameraJson.h"
#include "session/ColoringJson.h"
#include "session/InspectJson.h"

namespace qv {

std::string stateDumpJson(const StateSnapshot& s, const Scene& scene) {
  nlohmann::json camera = cameraStateToJson(s.camera);
  camera["position"] = vec3ToJson(s.frame.eye);
  camera["focal_point"] = vec3ToJson(s.frame.focal);
  camera["view_up"] = vec3ToJson(s.frame.up);
  nlohmann::json objects = nlohmann::json::array();
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const SceneObject& o = scene.at(i);
    const auto rows = toRowMajor(o.matrix);
    nlohmann::json coloring(nullptr);
    if (o.coloring.active() && o.colorField) {
      // The settings, and the scale drawn: the fixed range or the values'.
      coloring = nlohmann::json(coloringToJson(o.coloring));
      const ColorScale scale = colorScale(o.coloring, *o.colorField);
      coloring["association"] = associationName(o.colorField->association);
      coloring["drawn_range"] =
          scale.valid ? nlohmann::json::array({scale.min, scale.max}) : nlohmann::json(nullptr);
      coloring["range_kind"] = colorScaleKindName(scale.kind);
      coloring["clipped_below"] = scale.clippedBelow;
      coloring["clipped_above"] = scale.clippedAbove;
    }
    nlohmann::json series(nullptr);
    if (o.series) {
      const SeriesTrack& t = *o.series;
      series = {{"step", t.shown},
                {"steps", t.listing.steps.size()},
                {"time", t.shownTime()},
                {"step_file", t.listing.steps[t.shown].file},
                {"pending", t.pending ? nlohmann::json(*t.pending) : nlohmann::json(nullptr)},
                {"cache_budget_bytes", t.cache->budget()},
                {"cache_bytes", t.cache->bytes()}};
    }
    objects.push_back({{"name", o.name},
                       {"file", o.file.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.file)},
                       {"matrix", rows},
                       {"visible", o.visible},
                       {"clipped", o.clipped},
                       {"coloring", coloring},
                       {"series", series}});
  }
  nlohmann::json clip = nlohmann::json(sectionPlaneToJson(scene.section()));
  clip["picked"] = s.sectionPicked;
  clip["keeps_any_face"] = scene.sectionKeepsAnything();
  nlohmann::json measurements = nlohmann::json::array();
  for (const Measurement& m : scene.measurements()) {
    const auto a = scene.worldPoint(m.a), b = scene.worldPoint(m.b);
    if (!a || !b) {
      continue; // its object is gone: not shown, not listed
    }
    measurements.push_back({{"name", m.name},
                            {"a", vec3ToJson(*a)},
                            {"b", vec3ToJson(*b)},
                            {"distance", glm::length(*b - *a)},
                            {"a_object", scene.nameOf(m.a.object)},
                            {"b_object", scene.nameOf(m.b.object)}});
  }
  nlohmann::json doc = {
      {"camera", camera},
      {"view_size", {s.viewWidth, s.viewHeight}},
      {"mode", s.objectMode ? "object" : "camera"},
      {"selected", s.selected ? nlohmann::json(*s.selected) : nlohmann::json(nullptr)},
      {"objects", objects},
      {"clip", clip},
      {"measurements", measurements},
      {"data_time",
       scene.dataTime() ? nlohmann::json(*scene.dataTime()) : nlohmann::json(nullptr)}};
  return doc.dump(2) + "\n";
}

} // namespace qv
