// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The surface point under a display pixel, by a cell picker: snaps to a
// face, never to the background (double-click focus; probes and
// measurements will want the same).
#include "math/MathTypes.h"

#include <vtkType.h>

#include <optional>

class vtkProp;
class vtkRenderer;

namespace qv {

struct SurfaceHit {
  Vec3 point;          // world coordinates
  vtkIdType cell = -1; // the face of the picked prop's data
  vtkProp* prop = nullptr;
};

std::optional<SurfaceHit> pickSurface(vtkRenderer* renderer, int x, int y);

} // namespace qv
