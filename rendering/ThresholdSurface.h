// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a view draws of an object under a threshold (fields/Threshold.h,
// ParaView's Threshold): a surface's kept faces (the scene's points, a
// subset of its faces, with the map back to face ids), or for a volume the
// outer surface of its kept cells (vtkThreshold, then the surface filter), so
// material 2 of a multi-material grid is drawn as its own solid.
#include "scene/SceneObject.h"

#include <vtkSmartPointer.h>

#include <cstdint>
#include <vector>

class vtkPolyData;

namespace qv {

struct ThresholdedSurface {
  vtkSmartPointer<vtkPolyData> surface; // null: no threshold (draw the scene's)
  // Drawn cell c is the mesh's face faces[c] (a surface's threshold).
  std::vector<std::uint32_t> faces;
  // False for a volume's: its points and cells are the kept grid's, not the
  // mesh's (no vertex or face of the mesh to name).
  bool meshIds = true;
};

ThresholdedSurface thresholdSurface(const SceneObject& object);

} // namespace qv
