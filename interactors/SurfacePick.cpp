// SPDX-License-Identifier: BSD-3-Clause
#include "SurfacePick.h"

#include <vtkCellPicker.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

namespace qv {

std::optional<SurfaceHit> pickSurface(vtkRenderer* renderer, int x, int y) {
  if (!renderer) {
    return std::nullopt;
  }
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->SetTolerance(0.0005);
  if (!picker->Pick(x, y, 0.0, renderer) || picker->GetCellId() < 0) {
    return std::nullopt;
  }
  const double* p = picker->GetPickPosition();
  return SurfaceHit{Vec3(p[0], p[1], p[2]), picker->GetCellId(), picker->GetViewProp()};
}

} // namespace qv
