// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A distance measured between two surface points (issue 18). Each end is held
// in its object's own coordinates, so a measurement follows the object when
// object mode moves it; the distance is between the ends' world positions.
#include "core/ObjectId.h"
#include "math/MathTypes.h"

#include <string>
#include <vector>

namespace qv {

struct MeasureEnd {
  ObjectId object = kNoObject; // the scene object it lies on
  Vec3 point{0.0};             // in that object's coordinates (before its matrix)

  bool operator==(const MeasureEnd& o) const { return object == o.object && point == o.point; }
  bool operator!=(const MeasureEnd& o) const { return !(*this == o); }
};

struct Measurement {
  std::string name;
  MeasureEnd a;
  MeasureEnd b;
  // Model units between the ends' world positions when it was placed, kept
  // as it was (so a session file reads and writes back the same); what a
  // view, the dock and --dump-state show is measured from the ends now.
  double distance = 0.0;

  bool operator==(const Measurement& o) const {
    return name == o.name && a == o.a && b == o.b && distance == o.distance;
  }
  bool operator!=(const Measurement& o) const { return !(*this == o); }
};

// "m1", "m2", ...: the first not used by `existing`.
std::string nextMeasurementName(const std::vector<Measurement>& existing);

// The measurement as text, one line ("m1: 1.0000 from (x, y, z) to (x, y, z)"),
// what Copy puts on the clipboard; world points given.
std::string measurementText(const std::string& name, const Vec3& a, const Vec3& b);

} // namespace qv
