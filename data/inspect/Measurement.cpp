// SPDX-License-Identifier: BSD-3-Clause
#include "inspect/Measurement.h"

#include <algorithm>
#include <cstdio>

namespace qv {

std::string nextMeasurementName(const std::vector<Measurement>& existing) {
  for (std::size_t i = 1;; ++i) {
    const std::string name = "m" + std::to_string(i);
    if (std::none_of(existing.begin(), existing.end(),
                     [&](const Measurement& m) { return m.name == name; })) {
      return name;
    }
  }
}

std::string measurementText(const std::string& name, const Vec3& a, const Vec3& b) {
  char line[256];
  std::snprintf(line, sizeof line, "%s: %.6g from (%.6g, %.6g, %.6g) to (%.6g, %.6g, %.6g)",
                name.c_str(), glm::length(b - a), a.x, a.y, a.z, b.x, b.y, b.z);
  return line;
}

} // namespace qv
