// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A sample of a big surface's points, drawn by the surface's actor for the
// drags that come before its level-of-detail proxy is ready (a fraction of a
// second after a file opens or a bake): the full surface drawn instead would
// make those first drags stutter.
#include "StandInRepresentation.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

namespace qv {

class PointSampleRepresentation : public StandInRepresentation {
public:
  PointSampleRepresentation();
  ~PointSampleRepresentation() override;

  // The sample of `full` as it is now (made when it is not), about `budget`
  // points.
  vtkPolyDataMapper* mapperFor(vtkPolyData* full, vtkIdType budget);

private:
  vtkMTimeType sampleOf_ = 0;
};

} // namespace qv
