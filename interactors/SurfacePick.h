// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The surface point under a display pixel, by a cell picker: snaps to a
// face, never to the background (double-click focus, probes, measurements).
// Where no face is under it, the nearest point of a point cloud near the
// pixel, when the caller names the clouds' actors: a point is a pixel or
// two across, which no one hits exactly, so the pick snaps to it.
#include "math/MathTypes.h"

#include <vtkType.h>

#include <optional>
#include <vector>

class vtkProp;
class vtkRenderer;

namespace qv {

struct SurfaceHit {
  Vec3 point;          // world coordinates (a cloud's point itself)
  vtkIdType cell = -1; // the face of the picked prop's data (-1 for a point)
  vtkProp* prop = nullptr;
  vtkIdType vertex = -1; // a point cloud's point: the object's vertex id
};

class PickLocators;

// `pointProps`: the actors of points drawn as points (SceneRenderer::
// pointActors()), searched within a few pixels when no face is hit.
// `locators`: the view's cell locators (PickLocators.h); without them each
// pick tests every cell.
std::optional<SurfaceHit> pickSurface(vtkRenderer* renderer, int x, int y,
                                      const std::vector<vtkProp*>& pointProps = {},
                                      PickLocators* locators = nullptr);

} // namespace qv
