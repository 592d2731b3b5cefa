#pragma once
// Section planes and measurements <-> JSON, one spelling for session files
// and --dump-state:
//   plane:       {"enabled": true, "origin": [x, y, z], "normal": [x, y, z]}
//   measurement: {"name": "m1", "a": [x, y, z], "b": [x, y, z], "distance": d,
//                 "a_object": "box", "b_object": "box"}
// In a session the points are in their objects' coordinates (they follow the
// objects); the state dump adds the world points (docs/batch.md).
#include "inspect/Measurement.h"
#include "inspect/SectionPlane.h"
#include "session/JsonError.h"

#include <nlohmann/json.hpp>
#include <string>

namespace qv {

nlohmann::ordered_json sectionPlaneToJson(const SectionPlane& p);
// Strict, errors name `where` + the field. A normal that is not unit length
// is made so (a hand-written file may say [1, 0, 0] or [2, 0, 0]); a unit one
// is kept bit for bit, so a file read and written again is the same text.
SectionPlane sectionPlaneFromJson(const nlohmann::json& j, const std::string& where);

nlohmann::ordered_json measurementToJson(const Measurement& m);
Measurement measurementFromJson(const nlohmann::json& j, const std::string& where);

} // namespace qv
