// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A mesh's colouring <-> JSON, for session files and --dump-state:
//   {"array": "temperature", "component": "magnitude" | 0 | 1 | ...,
//    "colormap": "viridis", "range": [min, max] | null (automatic),
//    "log": false, "scalar_bar": true}
// and its threshold ("show only"): {"array": "mat_id", "min": 2, "max": 2}.
#include "fields/Coloring.h"
#include "fields/Threshold.h"
#include "session/JsonError.h"

#include <nlohmann/json.hpp>
#include <string>

namespace qv {

nlohmann::ordered_json coloringToJson(const Coloring& c);
// Strict, errors name `where` + the field; the settings are checked as
// --color-by checks them (a known colormap, a usable range).
Coloring coloringFromJson(const nlohmann::json& j, const std::string& where);

nlohmann::ordered_json thresholdToJson(const Threshold& t);
// Strict as coloringFromJson: an array name and a finite increasing range.
Threshold thresholdFromJson(const nlohmann::json& j, const std::string& where);

} // namespace qv
