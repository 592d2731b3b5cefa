// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The --dump-state document: camera, view size, mode, each object's world
// matrix, the section plane and the measurements (in world coordinates).
// Documented in docs/batch.md.
#include "math/CameraState.h"
#include "scene/Scene.h"

#include <optional>
#include <string>

namespace qv {

struct StateSnapshot {
  CameraState camera;
  CameraFrame frame; // what the VTK camera holds (position, focal point, up)
  int viewWidth = 0;
  int viewHeight = 0;
  bool objectMode = false;
  std::optional<std::string> selected;
  bool sectionPicked = false; // object mode moves the section plane
};

// Pretty-printed JSON with full double precision.
std::string stateDumpJson(const StateSnapshot& s, const Scene& scene);

} // namespace qv
