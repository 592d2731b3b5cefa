// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What lies under the cursor (v, the probe): the object, the face and its
// nearest vertex, the point in world and object coordinates, and every array
// of the object's data there: point arrays interpolated across the face (the
// cell's own weights), cell arrays as the face holds them.
#include "SurfacePick.h"
#include "scene/Scene.h"

#include <optional>
#include <string>
#include <vector>

namespace qv {

class PickLocators;
class SceneRenderer;

struct ProbeValue {
  std::string name;
  bool perPoint = true;
  std::vector<double> components;
};

struct ProbeReading {
  std::size_t object = 0;
  std::string objectName;
  Vec3 world{0.0};
  Vec3 local{0.0};       // in the object's coordinates
  vtkIdType face = -1;   // -1: a point cloud's point
  vtkIdType vertex = -1; // the face's corner nearest the point, or the point
  std::vector<ProbeValue> values;
};

// The reading at display point (x, y), or unset over the background (or
// over something that is not a scene object).
std::optional<ProbeReading> probeAt(vtkRenderer* renderer, const SceneRenderer& actors,
                                    const Scene& scene, int x, int y,
                                    PickLocators* locators = nullptr);

// One line for the status bar; `multiline` gives the in-view label's form.
std::string probeText(const ProbeReading& r, bool multiline);

} // namespace qv
