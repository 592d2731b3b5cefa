// SPDX-License-Identifier: BSD-3-Clause
#include "session/InspectJson.h"

#include "session/CameraJson.h"

#include <cmath>

namespace qv {
namespace {
using nlohmann::json;
using nlohmann::ordered_json;

ordered_json vec(const Vec3& v) {
  return ordered_json::array({v.x, v.y, v.z});
}

void onlyFields(const json& j, const std::string& where, std::initializer_list<const char*> keys) {
  if (!j.is_object()) {
    throw JsonFieldError(where + ": expected an object, got " + std::string(j.type_name()));
  }
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (const char* k : keys) {
      known = known || it.key() == k;
    }
    if (!known) {
      throw JsonFieldError(where + "." + it.key() + ": unknown field");
    }
  }
}
} // namespace

ObjectId requireObjectId(const json& j, const std::string& where) {
  if (!j.is_number_unsigned() || j.get<std::uint64_t>() == 0) {
    throw JsonFieldError(where + ": expected a mesh id (a whole number from 1), got " + j.dump());
  }
  return j.get<std::uint64_t>();
}

ordered_json sectionPlaneToJson(const SectionPlane& p) {
  ordered_json j;
  j["enabled"] = p.enabled;
  j["origin"] = vec(p.origin);
  j["normal"] = vec(p.normal);
  return j;
}

SectionPlane sectionPlaneFromJson(const json& j, const std::string& where) {
  onlyFields(j, where, {"enabled", "origin", "normal"});
  SectionPlane p;
  p.enabled = requireBool(requireField(j, "enabled", where), where + ".enabled");
  p.origin = requireVec3(requireField(j, "origin", where), where + ".origin");
  p.normal = requireVec3(requireField(j, "normal", where), where + ".normal");
  if (const std::string problem = sectionPlaneProblem(p.origin, p.normal); !problem.empty()) {
    throw JsonFieldError(where + ": " + problem);
  }
  if (std::abs(glm::length(p.normal) - 1.0) > 1e-12) {
    p.normal = glm::normalize(p.normal);
  }
  return p;
}

ordered_json measurementToJson(const Measurement& m) {
  ordered_json j;
  j["name"] = m.name;
  j["a"] = vec(m.a.point);
  j["b"] = vec(m.b.point);
  j["distance"] = m.distance;
  j["a_object"] = m.a.object;
  j["b_object"] = m.b.object;
  return j;
}

Measurement measurementFromJson(const json& j, const std::string& where) {
  onlyFields(j, where, {"name", "a", "b", "distance", "a_object", "b_object"});
  Measurement m;
  m.name = requireString(requireField(j, "name", where), where + ".name");
  m.a.point = requireVec3(requireField(j, "a", where), where + ".a");
  m.b.point = requireVec3(requireField(j, "b", where), where + ".b");
  m.distance = requireNumber(requireField(j, "distance", where), where + ".distance");
  m.a.object = requireObjectId(requireField(j, "a_object", where), where + ".a_object");
  m.b.object = requireObjectId(requireField(j, "b_object", where), where + ".b_object");
  if (m.name.empty()) {
    throw JsonFieldError(where + ": the name must not be empty");
  }
  if (m.distance < 0.0) {
    throw JsonFieldError(where + ".distance: must not be negative");
  }
  return m;
}

} // namespace qv
