// SPDX-License-Identifier: BSD-3-Clause
#include "SurfacePick.h"

#include "PickLocators.h"

#include <vtkCellPicker.h>
#include <vtkPointPicker.h>
#include <vtkProp.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>

namespace qv {
namespace {

// How near the pointer a cloud's point is taken, in pixels (VTK's tolerance
// is a fraction of the window's diagonal).
constexpr double kPointTolerancePixels = 6.0;

} // namespace

std::optional<SurfaceHit> pickSurface(vtkRenderer* renderer, int x, int y,
                                      const std::vector<vtkProp*>& pointProps,
                                      PickLocators* locators) {
  if (!renderer) {
    return std::nullopt;
  }
  // With the view's locators, the pickers work in their renderer (which
  // leaves the scene's renderer unmodified, its backing store valid).
  vtkRenderer* at = locators ? locators->pickRenderer(renderer) : renderer;
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->SetTolerance(0.0005);
  if (locators) {
    locators->prepare(picker, at);
  }
  const bool face = picker->Pick(x, y, 0.0, at) && picker->GetCellId() >= 0;
  const bool onPoints = face && std::find(pointProps.begin(), pointProps.end(),
                                          picker->GetViewProp()) != pointProps.end();
  if (face && !onPoints) {
    const double* p = picker->GetPickPosition();
    return SurfaceHit{Vec3(p[0], p[1], p[2]), picker->GetCellId(), picker->GetViewProp()};
  }
  if (pointProps.empty()) {
    return std::nullopt;
  }
  // The clouds' points only (their vertex cells), nearest the ray.
  auto points = vtkSmartPointer<vtkPointPicker>::New();
  const int* size = renderer->GetSize();
  points->SetTolerance(kPointTolerancePixels / std::max(1.0, std::hypot(size[0], size[1])));
  points->UseCellsOn();
  points->PickFromListOn();
  for (vtkProp* p : pointProps) {
    points->AddPickList(p);
  }
  if (!points->Pick(x, y, 0.0, at) || points->GetPointId() < 0) {
    return std::nullopt;
  }
  const double* p = points->GetPickPosition();
  SurfaceHit hit{Vec3(p[0], p[1], p[2]), -1, points->GetViewProp()};
  hit.vertex = points->GetPointId();
  return hit;
}

} // namespace qv
