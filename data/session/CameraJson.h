// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// CameraState <-> JSON, the one spelling used by --dump-state, session files
// and copy/paste of views:
//   {"q_rot": [x, y, z, w], "center": [x, y, z], "z_eye": d, "t": [x, y, z],
//    "view_angle": degrees, "parallel": false}
#include "math/CameraState.h"
#include "session/JsonError.h"

#include <nlohmann/json.hpp>
#include <string>

namespace qv {

nlohmann::json vec3ToJson(const Vec3& v);
nlohmann::json cameraStateToJson(const CameraState& s);

// Strict: every field present, of the right type, finite; q_rot not zero
// (it is renormalized). Errors name `where` + the field.
CameraState cameraStateFromJson(const nlohmann::json& j, const std::string& where);

// Field readers shared by the JSON formats; each throws JsonFieldError.
const nlohmann::json& requireField(const nlohmann::json& j, const char* key,
                                   const std::string& where);
double requireNumber(const nlohmann::json& j, const std::string& where);
Vec3 requireVec3(const nlohmann::json& j, const std::string& where);
bool requireBool(const nlohmann::json& j, const std::string& where);
std::string requireString(const nlohmann::json& j, const std::string& where);

} // namespace qv
