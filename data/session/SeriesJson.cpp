// SPDX-License-Identifier: BSD-3-Clause
#include "session/SeriesJson.h"

#include "session/JsonError.h"

namespace qv {

namespace {
const char* sourceName(SeriesSource s) {
  switch (s) {
  case SeriesSource::Listing:
    return "listing";
  case SeriesSource::Numbered:
    return "numbered";
  case SeriesSource::Files:
    return "files";
  case SeriesSource::None:
    break;
  }
  return "none";
}
} // namespace

nlohmann::ordered_json seriesToJson(const MeshEntry& m) {
  nlohmann::ordered_json j = {{"source", sourceName(m.series)}};
  if (!m.part.empty()) {
    j["part"] = m.part;
  }
  if (m.series == SeriesSource::Files) {
    j["steps"] = m.steps;
  }
  return j;
}

void seriesFromJson(const nlohmann::json& j, MeshEntry& m, const std::string& where) {
  if (!j.is_object()) {
    throw JsonFieldError(where + ": expected an object");
  }
  for (const auto& item : j.items()) {
    if (item.key() != "source" && item.key() != "part" && item.key() != "steps") {
      throw JsonFieldError(where + ": unknown field '" + item.key() + "'");
    }
  }
  const std::string source = j.contains("source") && j["source"].is_string()
                                 ? j["source"].get<std::string>()
                                 : std::string();
  if (source == "listing") {
    m.series = SeriesSource::Listing;
  } else if (source == "numbered") {
    m.series = SeriesSource::Numbered;
  } else if (source == "files") {
    m.series = SeriesSource::Files;
  } else {
    throw JsonFieldError(where + ".source: expected \"listing\", \"numbered\" or \"files\"");
  }
  if (j.contains("part")) {
    if (!j["part"].is_string() || m.series != SeriesSource::Listing) {
      throw JsonFieldError(where + ".part: a string, for a listing's part only");
    }
    m.part = j["part"].get<std::string>();
  }
  if (m.series == SeriesSource::Files) {
    if (!j.contains("steps") || !j["steps"].is_array() || j["steps"].empty()) {
      throw JsonFieldError(where + ".steps: expected the step files");
    }
    for (const auto& s : j["steps"]) {
      if (!s.is_string() || s.get<std::string>().empty()) {
        throw JsonFieldError(where + ".steps: expected file names");
      }
      m.steps.push_back(s.get<std::string>());
    }
  } else if (j.contains("steps")) {
    throw JsonFieldError(where + ".steps: only for \"source\": \"files\"");
  }
}

} // namespace qv
