// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Section planes and measurements <-> JSON, as session files spell them:
//   plane:       {"enabled": true, "origin": [x, y, z], "normal": [x, y, z]}
//   measurement: {"name": "m1", "a": [x, y, z], "b": [x, y, z], "distance": d,
//                 "a_object": 1, "b_object": 1}
// The objects are the session's mesh ids; the points are in their objects'
// coordinates (they follow the objects). --dump-state spells a plane the
// same and a measurement with object names and world points (docs/batch.md).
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

// A mesh id as a session file writes one: a whole number from 1.
ObjectId requireObjectId(const nlohmann::json& j, const std::string& where);

} // namespace qv
