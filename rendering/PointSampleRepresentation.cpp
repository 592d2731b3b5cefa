// SPDX-License-Identifier: BSD-3-Clause
#include "PointSampleRepresentation.h"

#include "LevelOfDetail.h"

#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>

namespace qv {

PointSampleRepresentation::PointSampleRepresentation() = default;
PointSampleRepresentation::~PointSampleRepresentation() = default;

vtkPolyDataMapper* PointSampleRepresentation::mapperFor(vtkPolyData* full, vtkIdType budget) {
  if (mapper_ && sampleOf_ == full->GetMTime()) {
    return mapper_;
  }
  mapperMade([] {
    auto m = vtkSmartPointer<vtkPolyDataMapper>::New();
    m->ScalarVisibilityOff(); // the surface's colour, for half a second
    return m;
  })->SetInputData(makePointSample(full, budget));
  sampleOf_ = full->GetMTime();
  return mapper_;
}

} // namespace qv
