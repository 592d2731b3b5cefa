// SPDX-License-Identifier: BSD-3-Clause
#include "session/ColoringJson.h"

#include "session/CameraJson.h"

#include <cmath>

namespace qv {

nlohmann::ordered_json coloringToJson(const Coloring& c) {
  nlohmann::ordered_json j;
  j["array"] = c.array;
  if (c.component < 0) {
    j["component"] = "magnitude";
  } else {
    j["component"] = c.component;
  }
  j["colormap"] = c.colormap;
  j["range"] = c.range ? nlohmann::ordered_json::array({(*c.range)[0], (*c.range)[1]})
                       : nlohmann::ordered_json(nullptr);
  if (c.autoRange != AutoRange::Smart) { // absent: the default (files before it read the same)
    j["auto_range"] = autoRangeName(c.autoRange);
  }
  j["log"] = c.log;
  j["scalar_bar"] = c.scalarBar;
  return j;
}

Coloring coloringFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) {
    throw JsonFieldError(where + ": expected an object");
  }
  for (const auto& item : j.items()) {
    const std::string& k = item.key();
    if (k != "array" && k != "component" && k != "colormap" && k != "range" && k != "auto_range" &&
        k != "log" && k != "scalar_bar") {
      throw JsonFieldError(where + ": unknown field '" + k + "'");
    }
  }
  Coloring c;
  c.array = requireString(requireField(j, "array", where), where + ".array");
  if (c.array.empty()) {
    throw JsonFieldError(where + ".array: must not be empty");
  }
  if (j.contains("component")) {
    const auto& v = j["component"];
    if (v.is_string() && v.get<std::string>() == "magnitude") {
      c.component = kMagnitude;
    } else if (v.is_number_integer() && v.get<long long>() >= 0 && v.get<long long>() < 1024) {
      c.component = static_cast<int>(v.get<long long>());
    } else {
      throw JsonFieldError(where + ".component: expected \"magnitude\" or a whole number from 0");
    }
  }
  if (j.contains("colormap")) {
    c.colormap = requireString(j["colormap"], where + ".colormap");
  }
  if (j.contains("range") && !j["range"].is_null()) {
    const auto& r = j["range"];
    if (!r.is_array() || r.size() != 2) {
      throw JsonFieldError(where + ".range: expected [min, max] or null");
    }
    c.range = std::array<double, 2>{requireNumber(r[0], where + ".range[0]"),
                                    requireNumber(r[1], where + ".range[1]")};
  }
  if (j.contains("auto_range")) {
    const auto mode = autoRangeFromName(requireString(j["auto_range"], where + ".auto_range"));
    if (!mode) {
      throw JsonFieldError(where + ".auto_range: expected \"auto\", \"full\" or \"percentile\"");
    }
    c.autoRange = *mode;
  }
  if (j.contains("log")) {
    c.log = requireBool(j["log"], where + ".log");
  }
  if (j.contains("scalar_bar")) {
    c.scalarBar = requireBool(j["scalar_bar"], where + ".scalar_bar");
  }
  if (const std::string problem = coloringProblem(c); !problem.empty()) {
    throw JsonFieldError(where + ": " + problem);
  }
  return c;
}

nlohmann::ordered_json thresholdToJson(const Threshold& t) {
  nlohmann::ordered_json j;
  j["array"] = t.array;
  j["min"] = t.min;
  j["max"] = t.max;
  return j;
}

Threshold thresholdFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) {
    throw JsonFieldError(where + ": expected an object");
  }
  for (const auto& item : j.items()) {
    if (item.key() != "array" && item.key() != "min" && item.key() != "max") {
      throw JsonFieldError(where + ": unknown field '" + item.key() + "'");
    }
  }
  Threshold t;
  for (const char* k : {"array", "min", "max"}) {
    if (!j.contains(k)) {
      throw JsonFieldError(where + "." + k + ": missing");
    }
  }
  if (!j["array"].is_string() || j["array"].get<std::string>().empty()) {
    throw JsonFieldError(where + ".array: expected the name of an array");
  }
  t.array = j["array"].get<std::string>();
  for (const auto& [k, v] : {std::pair<const char*, double*>{"min", &t.min}, {"max", &t.max}}) {
    if (!j[k].is_number()) {
      throw JsonFieldError(where + "." + k + ": expected a number");
    }
    *v = j[k].get<double>();
  }
  if (const std::string problem = thresholdProblem(t); !problem.empty()) {
    throw JsonFieldError(where + ": " + problem);
  }
  return t;
}

} // namespace qv
