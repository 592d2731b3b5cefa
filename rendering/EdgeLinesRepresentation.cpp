// SPDX-License-Identifier: BSD-3-Clause
#include "EdgeLinesRepresentation.h"

#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace qv {

EdgeLinesRepresentation::EdgeLinesRepresentation(vtkRenderer* renderer) : renderer_(renderer) {}

EdgeLinesRepresentation::~EdgeLinesRepresentation() {
  if (actor_) {
    renderer_->RemoveActor(actor_);
  }
}

void EdgeLinesRepresentation::update(const DrawState& s) {
  if (s.featureEdges == nullptr) {
    if (actor_) {
      actor_->SetVisibility(false);
    }
    return;
  }
  if (!actor_) {
    mapper_ = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper_->ScalarVisibilityOff();
    // Drawn over the faces they bound, not half hidden in them.
    mapper_->SetResolveCoincidentTopologyToPolygonOffset();
    mapper_->SetRelativeCoincidentTopologyLineOffsetParameters(-1.0, -4.0);
    mapper_->SetClippingPlanes(planes_);
    actor_ = vtkSmartPointer<vtkActor>::New();
    actor_->SetMapper(mapper_);
    actor_->PickableOff();
    vtkProperty* p = actor_->GetProperty();
    p->SetColor(0.08, 0.08, 0.1);
    p->LightingOff();
    p->SetLineWidth(1.5);
    renderer_->AddActor(actor_);
  }
  if (mapper_->GetInput() != s.featureEdges) {
    mapper_->SetInputData(s.featureEdges);
  }
  actor_->SetUserMatrix(s.placement);
  actor_->SetVisibility(s.object.visible);
}

void EdgeLinesRepresentation::setClipping(vtkPlaneCollection* planes) {
  planes_ = planes;
  if (mapper_) {
    mapper_->SetClippingPlanes(planes);
  }
}

} // namespace qv
