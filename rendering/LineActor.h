// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// An unlit, unpickable line actor of one colour, for guides drawn with the
// scene (the grid, normals, bounding boxes).
#include <vtkActor.h>
#include <vtkAlgorithm.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkSmartPointer.h>

namespace qv {

inline vtkSmartPointer<vtkActor> lineActor(vtkAlgorithm* source, double r, double g, double b) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto a = vtkSmartPointer<vtkActor>::New();
  a->SetMapper(mapper);
  a->PickableOff();
  a->GetProperty()->SetColor(r, g, b);
  a->GetProperty()->LightingOff();
  return a;
}

} // namespace qv
